#pragma once
// Internal to the report library: the gnuplot PNGs of a campaign page.
#include <string>
#include <vector>

#include "orbitank/campaign/campaign_runner.hpp"

namespace orbitank::report {

/// Writes dir/plots/*.png; returns the PNG paths, a warning in *warning.
std::vector<std::string> WriteCampaignPlots(const CampaignSpec& spec, const CampaignOutcome& out,
                                            const std::string& dir, std::string* warning);

}  // namespace orbitank::report
