#include "orbitank/common/param_visitor.hpp"

#include <cmath>

namespace orbitank {

void ParamVisitor::Reject(const char* key, const std::string& problem) {
  throw ConfigError(std::string(key) + ": " + problem);
}

bool ParamVisitor::Applies(const char*, bool applies, const char*) { return applies; }

std::string ParamPath::Name(const std::string& key) const {
  const std::string full = Full(key);
  const std::string where = locate_ ? locate_(full) : std::string();
  return where.empty() ? full : where + ": " + full;
}

void ParamPath::CheckAtLeast(const std::string& key, double v, double lo) const {
  Check(std::isfinite(v) && v >= lo, key, "must be >= ", lo, ", got ", v);
}

void ParamPath::CheckPositive(const std::string& key, double v) const {
  Check(std::isfinite(v) && v > 0.0, key, "must be > 0, got ", v);
}

void ParamPath::CheckPerJoint(const std::string& key, const VectorX& v, const ParamContext& ctx,
                              bool optional) const {
  if (optional && v.size() == 0) return;
  if (ctx.njoints >= 0)
    Check(v.size() == ctx.njoints, key, v.size(), " values given, the robot has ", ctx.njoints,
          " joints");
  for (Eigen::Index i = 0; i < v.size(); ++i)
    Check(std::isfinite(v[i]), key, "value ", i, " is not finite");
}

}  // namespace orbitank
