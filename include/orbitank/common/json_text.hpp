// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// JSON text written by hand (no JSON library): a quoted, escaped string and a number.
#include <string>
#include <string_view>

namespace orbitank {

/// s as a JSON string literal. '<' is escaped too, so the text can sit inside an HTML <script>.
std::string JsonString(std::string_view s);

/// v with `digits` significant digits; NaN and infinities (not JSON) become null.
std::string JsonNumber(double v, int digits = 9);

}  // namespace orbitank
