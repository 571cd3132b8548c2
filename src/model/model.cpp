#include "orbitank/model/model.hpp"

namespace orbitank {

int Model::FrameIndex(const std::string& frame_name) const {
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].name == frame_name) return static_cast<int>(i);
  }
  return -1;
}

VectorX Model::Neutral() const {
  VectorX q = VectorX::Zero(nq);
  if (floating()) q[6] = 1.0;  // quaternion x y z w = (0, 0, 0, 1)
  return q;
}

}  // namespace orbitank
