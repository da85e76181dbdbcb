// Chariot III's legs by name, for tests written about it: FL, FR, HL, HR in the order of
// robots/chariot3.yaml.
#pragma once

#include <array>

namespace pedgait::testing_support {

inline constexpr int kChariotLegs = 4;
enum ChariotLeg : int { FL = 0, FR = 1, HL = 2, HR = 3 };
inline constexpr std::array<const char*, kChariotLegs> kChariotLegNames = {"FL", "FR", "HL", "HR"};

}  // namespace pedgait::testing_support
