#include "interp/CodeTable.hpp"

#include <fmt/format.h>

namespace nurbsd::interp {

const char* to_string(CodeGroup group) {
  switch (group) {
    case CodeGroup::non_modal: return "non-modal";
    case CodeGroup::motion: return "motion";
    case CodeGroup::plane: return "plane";
    case CodeGroup::distance: return "distance mode";
    case CodeGroup::arc_distance: return "arc centre distance mode";
    case CodeGroup::feed_mode: return "feed rate mode";
    case CodeGroup::units: return "units";
    case CodeGroup::cutter_comp: return "cutter compensation";
    case CodeGroup::tool_length: return "tool length offset";
    case CodeGroup::work_offset: return "work offset";
    case CodeGroup::path_control: return "path control";
    case CodeGroup::retract_mode: return "canned cycle return mode";
    case CodeGroup::spindle_mode: return "spindle speed mode";
    case CodeGroup::stop: return "stopping";
    case CodeGroup::tool_change: return "tool change";
    case CodeGroup::spindle: return "spindle";
    case CodeGroup::coolant: return "coolant";
    case CodeGroup::output: return "digital output";
    case CodeGroup::subprogram: return "subprogram";
    case CodeGroup::count: break;
  }
  return "?";
}

std::string g_name(int key) {
  return key % 10 == 0 ? fmt::format("G{}", key / 10) : fmt::format("G{}.{}", key / 10, key % 10);
}

CodeLookup lookup_g(int key) {
  using G = CodeGroup;
  switch (key) {
    case 0: case 10: case 20: case 30: case 52: case 62: case 800: return {G::motion, {}};
    case 730: case 810: case 820: case 830: case 850: case 890: return {G::motion, {}};
    case 40: case 53: return {G::non_modal, {}};
    case 100: case 280: case 281: case 300: case 301: case 520: case 530: return {G::non_modal, {}};
    case 920: case 921: case 922: case 923: return {G::non_modal, {}};
    case 170: case 180: case 190: return {G::plane, {}};
    case 200: case 210: return {G::units, {}};
    case 400: case 410: case 411: case 420: case 421: return {G::cutter_comp, {}};
    case 430: case 431: case 490: return {G::tool_length, {}};
    case 540: case 550: case 560: case 570: case 580: case 590: case 591: case 592: case 593:
      return {G::work_offset, {}};
    case 610: case 611: case 640: return {G::path_control, {}};
    case 900: case 910: return {G::distance, {}};
    case 901: case 911: return {G::arc_distance, {}};
    case 940: return {G::feed_mode, {}};
    case 960: case 970: return {G::spindle_mode, {}};
    case 980: case 990: return {G::retract_mode, {}};

    case 50: case 51:
      return {{}, fmt::format("{} (spline) is not supported: use G5.2/G5.3 or G6.2 NURBS", g_name(key))};
    case 70: case 80: return {{}, fmt::format("{} (lathe diameter mode) is not supported", g_name(key))};
    case 330: case 331: case 760: return {{}, fmt::format("{} (threading) is not supported", g_name(key))};
    case 382: case 383: case 384: case 385:
      return {{}, fmt::format("{} (probing) is not supported", g_name(key))};
    case 432:
      return {{}, "G43.2 (additional tool length offset) is not supported: use G43 H or G43.1"};
    case 740: case 840:
      return {{}, fmt::format("{} (tapping cycle) needs the feed synchronised with the spindle's encoder, "
                              "which nurbsd does not do", g_name(key))};
    case 841: return {{}, "G84.1 is not a canned cycle of LinuxCNC"};
    case 860: case 870: case 880:
      return {{}, fmt::format("{} (boring cycle) stops, orients or restarts the spindle, which this machine "
                              "does not have: use G85 or G89", g_name(key))};
    case 700: case 710: case 720: case 711: case 721:
      return {{}, fmt::format("{} (lathe cycle) is not supported on a milling machine", g_name(key))};
    case 930: return {{}, "G93 (inverse time feed) is not supported: only G94 (feed per minute)"};
    case 950: return {{}, "G95 (feed per revolution) is not supported: only G94 (feed per minute)"};
    default: break;
  }
  return {{}, fmt::format("{} is not a G code of RS274/NGC, Fanuc or LinuxCNC", g_name(key))};
}

CodeLookup lookup_m(int number) {
  using G = CodeGroup;
  switch (number) {
    case 0: case 1: case 2: case 30: case 60: return {G::stop, {}};
    case 3: case 4: case 5: return {G::spindle, {}};
    case 6: case 61: return {G::tool_change, {}};  // M61 Q: the tool in the spindle, without a change
    case 7: case 8: case 9: return {G::coolant, {}};
    case 48: case 49: case 50: case 51: case 52: case 53:
      return {{}, fmt::format("M{} (override switches) is not supported", number)};
    case 62: case 63: case 64: case 65: return {G::output, {}};
    case 66: case 67: case 68:
      return {{}, fmt::format("M{} (waiting on inputs, analog outputs) is not supported: M62-M65 switch digital "
                              "outputs", number)};
    case 70: case 71: case 72: case 73:
      return {{}, fmt::format("M{} (saving modal state) is not supported", number)};
    case 98: case 99: return {G::subprogram, {}};
    default: break;
  }
  if (number >= 100 && number <= 199)
    return {{}, fmt::format("M{} (user-defined M code) is not supported", number)};
  return {{}, fmt::format("M{} is not a supported M code: expected M0 M1 M2 M3 M4 M5 M6 M7 M8 M9 M30 "
                          "M60 M62 M63 M64 M65",
                          number)};
}

}  // namespace nurbsd::interp
