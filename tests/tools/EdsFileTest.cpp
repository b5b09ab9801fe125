// The shipped machines/nurbsd-drive.eds, read as a CiA 306 INI file, describes exactly the
// simulator's object dictionary: same objects, sub-indices, names, types, access, mapping,
// defaults and limits. Regenerate with `nurbs-drive-sim --write-eds machines/nurbsd-drive.eds
// --write-io-eds machines/nurbsd-io.eds`; both shipped files are what the simulator writes now.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "tests/tools/DriveOnBus.hpp"
#include "tools/nurbs-drive-sim/EdsWriter.hpp"
#include "tools/nurbs-drive-sim/SimulatedIoNode.hpp"

namespace nurbsd::drive_sim::test {
namespace {

using Section = std::map<std::string, std::string>;
using Ini = std::map<std::string, Section>;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  const auto e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::string upper(std::string s) {
  for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// CiA 306: section and key names are case-insensitive; ';' starts a comment line.
Ini read_ini(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot read " << path;
  Ini ini;
  std::string section;
  for (std::string line; std::getline(in, line);) {
    line = trim(line);
    if (line.empty() || line[0] == ';') continue;
    if (line.front() == '[' && line.back() == ']') {
      section = upper(line.substr(1, line.size() - 2));
      EXPECT_FALSE(ini.contains(section)) << "section [" << section << "] twice";
      ini[section];
      continue;
    }
    const auto eq = line.find('=');
    EXPECT_NE(eq, std::string::npos) << "not key=value: " << line;
    if (eq == std::string::npos) continue;
    ini[section][upper(trim(line.substr(0, eq)))] = trim(line.substr(eq + 1));
  }
  return ini;
}

std::int64_t number(const std::string& text, std::uint8_t node_id) {
  const std::string t = upper(text);
  if (const auto at = t.find("$NODEID"); at != std::string::npos) {
    std::string rest = t.substr(0, at) + t.substr(at + 7);
    rest.erase(std::remove(rest.begin(), rest.end(), '+'), rest.end());
    return (rest.empty() ? 0 : std::stoll(rest, nullptr, 0)) + node_id;
  }
  return std::stoll(t, nullptr, 0);
}

std::string hex4(unsigned v) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "%04X", v);
  return buf;
}

void expect_entry_matches(const Section& s, const ObjectEntry& e, std::uint8_t node_id, const std::string& where) {
  EXPECT_EQ(s.at("PARAMETERNAME"), e.name) << where;
  EXPECT_EQ(number(s.at("OBJECTTYPE"), 0), 0x7) << where;
  EXPECT_EQ(number(s.at("DATATYPE"), 0), std::int64_t(e.type)) << where;
  EXPECT_EQ(s.at("ACCESSTYPE"), eds_name(e.access)) << where;
  EXPECT_EQ(number(s.at("PDOMAPPING"), 0), e.pdo_mappable ? 1 : 0) << where;
  if (e.type == DataType::visible_string) {
    EXPECT_EQ(s.at("DEFAULTVALUE"), e.default_text) << where;
  } else {
    EXPECT_EQ(number(s.at("DEFAULTVALUE"), node_id), e.default_number + (e.node_relative ? node_id : 0)) << where;
  }
  EXPECT_EQ(s.contains("LOWLIMIT"), e.low_limit.has_value()) << where;
  if (e.low_limit && s.contains("LOWLIMIT")) {
    EXPECT_EQ(number(s.at("LOWLIMIT"), 0), *e.low_limit) << where;
  }
  EXPECT_EQ(s.contains("HIGHLIMIT"), e.high_limit.has_value()) << where;
  if (e.high_limit && s.contains("HIGHLIMIT")) {
    EXPECT_EQ(number(s.at("HIGHLIMIT"), 0), *e.high_limit) << where;
  }
}

TEST(EdsFile, DescribesExactlyTheSimulatorsDictionary) {
  const Ini eds = read_ini(NURBSD_DRIVE_EDS);
  DriveSettings settings;
  settings.node_id = 5;  // node-relative defaults must evaluate for any node
  DriveOnBus bus({settings});
  const ObjectDictionary& od = bus.drive().dictionary();

  for (const auto& [index, info] : od.objects()) {
    const std::string name = hex4(index);
    ASSERT_TRUE(eds.contains(name)) << "[" << name << "] missing";
    const Section& s = eds.at(name);
    const auto entries = od.entries(index);
    if (info.code == ObjectCode::var) {
      ASSERT_EQ(entries.size(), 1u);
      expect_entry_matches(s, *entries[0], 5, name);
      continue;
    }
    EXPECT_EQ(s.at("PARAMETERNAME"), info.name) << name;
    EXPECT_EQ(number(s.at("OBJECTTYPE"), 0), std::int64_t(info.code)) << name;
    EXPECT_EQ(number(s.at("SUBNUMBER"), 0), std::int64_t(entries.size())) << name;
    for (const ObjectEntry* e : entries) {
      char sub[16];
      std::snprintf(sub, sizeof sub, "SUB%X", e->sub);
      ASSERT_TRUE(eds.contains(name + sub)) << "[" << name << sub << "] missing";
      expect_entry_matches(eds.at(name + sub), *e, 5, name + sub);
    }
  }

  // Nothing in the file that the simulator does not have, and the object lists are complete.
  std::set<std::uint16_t> listed;
  for (const char* list : {"MANDATORYOBJECTS", "OPTIONALOBJECTS", "MANUFACTUREROBJECTS"}) {
    ASSERT_TRUE(eds.contains(list)) << list;
    const Section& s = eds.at(list);
    const auto count = number(s.at("SUPPORTEDOBJECTS"), 0);
    for (std::int64_t i = 1; i <= count; ++i) listed.insert(std::uint16_t(number(s.at(std::to_string(i)), 0)));
  }
  std::set<std::uint16_t> in_dictionary;
  for (const auto& [index, info] : od.objects()) in_dictionary.insert(index);
  EXPECT_EQ(listed, in_dictionary);
  for (const auto& [section, keys] : eds) {
    if (section.size() < 4 || section.find_first_not_of("0123456789ABCDEF") < 4) continue;
    const auto index = std::uint16_t(std::stoul(section.substr(0, 4), nullptr, 16));
    EXPECT_TRUE(od.has_object(index)) << "[" << section << "] is not in the simulator";
    if (section.size() > 4) {
      const auto sub = std::uint8_t(std::stoul(section.substr(7), nullptr, 16));
      EXPECT_NE(od.find(index, sub), nullptr) << "[" << section << "] is not in the simulator";
    }
  }
  const Section& device = eds.at("DEVICEINFO");
  EXPECT_EQ(device.at("NROFRXPDO"), "4");
  EXPECT_EQ(device.at("NROFTXPDO"), "4");
  EXPECT_EQ(device.at("SIMPLEBOOTUPSLAVE"), "1");
}

TEST(EdsFile, MandatoryObjectsAreTheThreeOfCia301) {
  const Ini eds = read_ini(NURBSD_DRIVE_EDS);
  const Section& mandatory = eds.at("MANDATORYOBJECTS");
  EXPECT_EQ(mandatory.at("SUPPORTEDOBJECTS"), "3");
  EXPECT_EQ(number(mandatory.at("1"), 0), 0x1000);
  EXPECT_EQ(number(mandatory.at("2"), 0), 0x1001);
  EXPECT_EQ(number(mandatory.at("3"), 0), 0x1018);
}

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << "cannot read " << path;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The drive's file is checked entry by entry above; the I/O node's (python canopen reads it in the
// VM test) and the drive's are byte for byte what `--write-eds` / `--write-io-eds` write today.
TEST(EdsFile, TheShippedFilesAreWhatTheSimulatorWritesNow) {
  const auto segment = hal::LoopbackSegment::create();
  const auto bus = segment->attach();
  const SimulatedDrive drive(DriveSettings{}, *bus, nullptr);
  std::ostringstream drive_eds;
  write_eds(drive_eds, drive.dictionary());
  EXPECT_EQ(drive_eds.str(), file_text(NURBSD_DRIVE_EDS)) << "regenerate machines/nurbsd-drive.eds";
  const SimulatedIoNode io(1, *bus, nullptr);
  std::ostringstream io_eds;
  write_eds(io_eds, io.dictionary(), io_eds_device());
  EXPECT_EQ(io_eds.str(), file_text(NURBSD_IO_EDS)) << "regenerate machines/nurbsd-io.eds";
}

}  // namespace
}  // namespace nurbsd::drive_sim::test
