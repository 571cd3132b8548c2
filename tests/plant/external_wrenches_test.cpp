// The external-wrench stage: the time profiles of the scripted wrenches.
#include <gtest/gtest.h>

#include "../../src/plant/external_wrenches.hpp"

namespace orbitank {
namespace {

TEST(ExternalWrenches, ProfilesOfStepPulseAndRamp) {
  ExternalWrenchScript w;
  w.start = 1.0;
  w.duration = 0.5;
  w.kind = WrenchProfile::kStep;
  EXPECT_EQ(plant::ProfileScale(w, 0.999), 0.0);
  EXPECT_EQ(plant::ProfileScale(w, 1.0), 1.0);
  EXPECT_EQ(plant::ProfileScale(w, 10.0), 1.0);  // duration ignored
  w.kind = WrenchProfile::kPulse;
  EXPECT_EQ(plant::ProfileScale(w, 0.999), 0.0);
  EXPECT_EQ(plant::ProfileScale(w, 1.2), 1.0);
  EXPECT_EQ(plant::ProfileScale(w, 1.5), 0.0);  // [start, start + duration)
  w.kind = WrenchProfile::kRamp;
  EXPECT_EQ(plant::ProfileScale(w, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(plant::ProfileScale(w, 1.125), 0.25);
  EXPECT_EQ(plant::ProfileScale(w, 1.5), 1.0);
  EXPECT_EQ(plant::ProfileScale(w, 3.0), 1.0);
}

}  // namespace
}  // namespace orbitank
