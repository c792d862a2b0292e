// The impact engine's contact theories are the shared sphere-contact library (libs/contact),
// which md and coating call too; they are re-exported here so that impact code and tests read
// them as maic::impact names.
#pragma once

#include "maic/contact/elastic.hpp"
#include "maic/contact/spheres.hpp"

namespace maic::impact {
using namespace maic::contact;
}  // namespace maic::impact
