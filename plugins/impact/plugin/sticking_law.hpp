// impact.sticking_law: the critical sticking velocity of the real guest on the real host from
// the continuum law of Thornton & Ning (1998) calibrated on the MD size ladder
// (workflows/md_size_ladder.yaml, docs/sticking.md). The formula is in libs/contact
// (maic/contact/sticking.hpp), the calibration fit in plugin/sticking_fit.hpp. The component
// writes a `critical_velocity` table (the shared schema) that coating.alonso_quality reads:
// deterministic quantiles of the propagated v_crit distribution, with the law's validity ranges
// (maic/validity.hpp).
#pragma once

#include "maic/plugin.hpp"

namespace maic::impact_plugin {

Component sticking_law();

}  // namespace maic::impact_plugin
