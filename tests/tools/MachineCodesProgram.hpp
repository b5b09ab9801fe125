#pragma once
// The M-code job of issue #21 that nurbs-plan's and the daemon's tests both run (on the gantry of
// machines/gantry-xyz.toml: tool 2 is 75 mm long). Line numbers matter: the stops and the first
// cut are asserted at theirs.

namespace nurbsd::test {

inline constexpr int machine_codes_first_cut_line = 9;

inline constexpr const char* machine_codes_program =
    "(tool change, spindle, coolant, a program stop)\n"  // 1
    "G21 G90 G17 G54 G64\n"                              // 2
    "T2 M6\n"                                            // 3
    "G43 H2\n"                                           // 4
    "S12000 M3\n"                                        // 5
    "G0 X10 Y10 Z-20\n"                                  // 6
    "M8\n"                                               // 7
    "F1200\n"                                            // 8
    "G1 Z-30\n"                                          // 9: the first cut
    "G1 X40\n"                                           // 10
    "M0\n"                                               // 11
    "G1 Y30\n"                                           // 12
    "G1 X10\n"                                           // 13
    "G0 Z-20\n"                                          // 14
    "M5 M9 M30\n";                                       // 15

}  // namespace nurbsd::test
