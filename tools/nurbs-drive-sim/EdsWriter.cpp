#include "tools/nurbs-drive-sim/EdsWriter.hpp"

#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <fmt/ostream.h>

namespace nurbsd::drive_sim {

namespace {
std::string default_value(const ObjectEntry& entry) {
  if (entry.type == DataType::visible_string) return entry.default_text;
  if (entry.node_relative) return fmt::format("$NODEID+0x{:X}", entry.default_number);
  if (is_signed(entry.type)) return fmt::format("{}", entry.default_number);
  return fmt::format("0x{:X}", entry.default_number);
}

void write_entry(std::ostream& out, const std::string& section, const ObjectEntry& entry) {
  fmt::print(out, "[{}]\nParameterName={}\nObjectType=0x7\nDataType=0x{:04X}\nAccessType={}\n", section, entry.name,
             unsigned(entry.type), eds_name(entry.access));
  if (entry.low_limit) fmt::print(out, "LowLimit={}\n", *entry.low_limit);
  if (entry.high_limit) fmt::print(out, "HighLimit={}\n", *entry.high_limit);
  fmt::print(out, "DefaultValue={}\nPDOMapping={}\n\n", default_value(entry), entry.pdo_mappable ? 1 : 0);
}

void write_object_list(std::ostream& out, const char* section, const std::vector<std::uint16_t>& indices) {
  fmt::print(out, "[{}]\nSupportedObjects={}\n", section, indices.size());
  for (std::size_t i = 0; i < indices.size(); ++i) fmt::print(out, "{}=0x{:04X}\n", i + 1, indices[i]);
  fmt::print(out, "\n");
}
}  // namespace

const EdsDevice& drive_eds_device() {
  static const EdsDevice drive{
      "nurbsd-drive.eds", "nurbsd simulated CiA 402 servo drive (cyclic synchronous position, profile velocity)",
      "nurbsd drive simulator", 0x402,
      "Profile velocity mode (0x6060 = 3, a spindle): 0x60FF target velocity, ramps 0x6083 and 0x6084.\n"
      "Positions in encoder counts, velocities in counts/s, accelerations in counts/s^2.\n"
      "Heartbeat consumer (CiA 301 0x1016, 4 producers): monitoring starts with a producer's first\n"
      "heartbeat; a gap over its time is EMCY 0x8130, then 0x1029 sub 1 (NMT) and 0x6007 (drive).\n"
      "0x6007 abort connection: 0 none, 1 fault (0x605E reaction), 2 disable voltage, 3 quick stop\n"
      "(0x605A); also on NMT Stopped or reset communication while Operational, and on SYNC loss\n"
      "(EMCY 0x8100) when SYNC monitoring is on (nurbs-drive-sim --sync-loss-cycles).\n"
      "A drive braking with no SYNC coming brakes on its own clock.\n"
      "0x2000..0x2007 inject faults for tests: stop heartbeat, stop SDO, fault with an EMCY code, extra\n"
      "following error, quick stop by itself, stop TPDO, position jump (counts), ignore SYNC.\n\n"};
  return drive;
}

const EdsDevice& io_eds_device() {
  static const EdsDevice io{"nurbsd-io.eds", "nurbsd simulated CiA 401 digital I/O module (8 inputs, 8 outputs)",
                            "nurbsd I/O simulator", 0x401,
                            "Outputs 0x6200:01 (coolant, M62-M65), inputs 0x6000:01 (not wired).\n"};
  return io;
}

void write_eds(std::ostream& out, const ObjectDictionary& od, const EdsDevice& device) {
  unsigned rpdos = 0, tpdos = 0;
  std::vector<std::uint16_t> mandatory, optional, manufacturer;
  for (const auto& [index, info] : od.objects()) {
    if (index >= 0x1400 && index < 0x1600) ++rpdos;
    if (index >= 0x1800 && index < 0x1A00) ++tpdos;
    if (index == 0x1000 || index == 0x1001 || index == 0x1018) mandatory.push_back(index);
    else if (index >= 0x2000 && index < 0x6000) manufacturer.push_back(index);
    else optional.push_back(index);
  }
  std::vector<std::string> comment;
  for (std::size_t at = 0, end; (end = std::string_view(device.comment).find('\n', at)) != std::string_view::npos;
       at = end + 1)
    comment.emplace_back(device.comment + at, end - at);
  std::string comment_lines;
  for (std::size_t i = 0; i < comment.size(); ++i) comment_lines += fmt::format("Line{}={}\n", i + 1, comment[i]);
  fmt::print(out,
             "; Electronic data sheet of the {} (tools/nurbs-drive-sim).\n"
             "; Written by `nurbs-drive-sim --write-eds`; tests/tools checks it against the simulator.\n\n"
             "[FileInfo]\nFileName={}\nFileVersion=1\nFileRevision=0\nEDSVersion=4.0\n"
             "Description={}\n"
             "CreationTime=12:00AM\nCreationDate=12-12-2026\nCreatedBy=nurbsd\n"
             "ModificationTime=12:00AM\nModificationDate=12-12-2026\nModifiedBy=nurbsd\n\n"
             "[DeviceInfo]\nVendorName=nurbsd\nVendorNumber=0x0\nProductName={}\n"
             "ProductNumber=0x{:X}\nRevisionNumber=0x10000\nOrderCode=nurbs-drive-sim\n"
             "BaudRate_10=1\nBaudRate_20=1\nBaudRate_50=1\nBaudRate_125=1\nBaudRate_250=1\nBaudRate_500=1\n"
             "BaudRate_800=1\nBaudRate_1000=1\nSimpleBootUpMaster=0\nSimpleBootUpSlave=1\nGranularity=8\n"
             "DynamicChannelsSupported=0\nGroupMessaging=0\nNrOfRXPDO={}\nNrOfTXPDO={}\nLSS_Supported=0\n\n"
             "[DummyUsage]\nDummy0001=0\nDummy0002=0\nDummy0003=0\nDummy0004=0\nDummy0005=0\nDummy0006=0\n"
             "Dummy0007=0\n\n"
             "[Comments]\nLines={}\n{}\n",
             device.description, device.file_name, device.description, device.product_name, device.product_number,
             rpdos, tpdos, comment.size(), comment_lines);
  write_object_list(out, "MandatoryObjects", mandatory);
  write_object_list(out, "OptionalObjects", optional);
  write_object_list(out, "ManufacturerObjects", manufacturer);
  for (const auto& [index, info] : od.objects()) {
    const auto entries = od.entries(index);
    const std::string section = fmt::format("{:04X}", index);
    if (info.code == ObjectCode::var) {
      write_entry(out, section, *entries.front());
      continue;
    }
    fmt::print(out, "[{}]\nParameterName={}\nObjectType=0x{:X}\nSubNumber={}\n\n", section, info.name,
               unsigned(info.code), entries.size());
    for (const ObjectEntry* entry : entries) write_entry(out, fmt::format("{}sub{:X}", section, entry->sub), *entry);
  }
}

}  // namespace nurbsd::drive_sim
