// Reading a file's luminous-opening dimensions into a LuminousOpening (its shape by LM-63's
// sign conventions, or EULUMDAT's b1 = 0 for a circle).
#pragma once

#include "luxbound/photometry/photometry.h"

namespace luxbound::photometry {

// IES width, length, height in metres, signs as given.
LuminousOpening classify_ies_opening(double width, double length, double height);

// EULUMDAT luminous area: length/diameter, width (0: circular), mean side height, metres.
LuminousOpening classify_ldt_opening(double length, double width, double height);

}  // namespace luxbound::photometry
