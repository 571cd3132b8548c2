// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The page of a campaign (part of the orbitank_report library), written into its folder:
//   index.html          pass rate and its interval, what the runs demonstrate, per-metric
//                       statistics with the worst runs linked to their replay pages, groups
//                       and rates, and the plots
//   plots/*.png         histogram and ECDF of each worst metric, each worst metric against each
//                       numeric varied key (sensitivity), a pass/fail map of a 2-D grid
// The kept runs get their plots and 3D replay pages (replay_page.hpp) under runs/<id>/.
#include <string>
#include <vector>

#include "orbitank/campaign/campaign_runner.hpp"

namespace orbitank {

/// Writes the page (and, with plots, the PNGs and the kept runs' plots); returns warnings.
std::vector<std::string> WriteCampaignPage(const CampaignSpec& spec, CampaignOutcome& outcome,
                                           const std::string& dir, bool plots);

/// The campaign pages under root/campaigns/*/index.html (for the report's index), sorted.
std::vector<std::string> CampaignPagesUnder(const std::string& root);

}  // namespace orbitank
