#include "hal/dds/DdsSecurity.hpp"

#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#ifndef NURBSD_DDS_SECURITY_PLUGINS
#error "NURBSD_DDS_SECURITY_PLUGINS: the folder of Cyclone's DDS Security plugins (set by hal/dds/CMakeLists.txt)"
#endif

namespace nurbsd::hal {

namespace {

constexpr const char* identity_files[] = {"identity_ca.pem", "identity.pem",    "identity.key",
                                          "permissions_ca.pem", "governance.p7s", "permissions.p7s"};

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("identity: cannot read " + file.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string file_uri(const std::filesystem::path& file) { return "file:" + file.string(); }

std::string plugin(const char* name) { return std::string(NURBSD_DDS_SECURITY_PLUGINS) + "/lib" + name + ".so"; }

}  // namespace

DdsSecurity DdsSecurity::insecure() { return {}; }

DdsSecurity DdsSecurity::from_identity(const std::filesystem::path& folder) {
  DdsSecurity security;
  security.folder_ = std::filesystem::absolute(folder);
  for (const char* name : identity_files) {
    const std::filesystem::path file = security.folder_ / name;
    if (!std::ifstream(file)) throw std::runtime_error("identity " + folder.string() + ": cannot read " + file.string());
  }
  // Like ssh with its keys: a private key that others may read is no secret any more.
  const auto key = std::filesystem::status(security.folder_ / "identity.key").permissions();
  using std::filesystem::perms;
  if ((key & (perms::group_all | perms::others_all)) != perms::none) {
    throw std::runtime_error("identity " + folder.string() + ": identity.key may be read by others than its owner (chmod 0600 it)");
  }
  // The permissions are signed in clear text (smime -text): what the grant says is what we read.
  const std::string permissions = read_text(security.folder_ / "permissions.xml");
  std::smatch found;
  if (!std::regex_search(permissions, found, std::regex("<subject_name>([^<]+)</subject_name>"))) {
    throw std::runtime_error("identity " + folder.string() + ": permissions.xml names no subject");
  }
  security.subject_ = found[1];
  security.machines_.clear();
  const std::regex subscribe_rule(
      "<subscribe><topics>((?:<topic>[^<]*</topic>)*)</topics><partitions>((?:<partition>[^<]*</partition>)*)</partitions>");
  const std::regex partition("<partition>([^<]+)</partition>");
  for (auto rule = std::sregex_iterator(permissions.begin(), permissions.end(), subscribe_rule);
       rule != std::sregex_iterator(); ++rule) {
    if ((*rule)[1].str().find("<topic>nurbsd_v2_status</topic>") == std::string::npos) continue;
    const std::string partitions = (*rule)[2];
    for (auto it = std::sregex_iterator(partitions.begin(), partitions.end(), partition); it != std::sregex_iterator();
         ++it) {
      security.machines_.push_back((*it)[1]);
    }
  }
  return security;
}

DdsSecurity DdsSecurity::from_command_line(const std::string& program, const std::string& identity, bool insecure) {
  if (insecure && !identity.empty()) throw std::runtime_error(program + ": --identity and --insecure exclude each other");
  if (insecure) return DdsSecurity::insecure();
  if (identity.empty()) {
    throw std::runtime_error(program +
                             ": no DDS identity: give --identity DIR (an identity folder made by tools/nurbsd-cell, "
                             "or $NURBSD_IDENTITY), or --insecure for an unauthenticated, unencrypted domain");
  }
  return from_identity(identity);
}

void DdsSecurity::apply(dds_qos_t* qos) const {
  if (!secure()) return;
  dds_qset_prop(qos, "dds.sec.auth.library.path", plugin("dds_security_auth").c_str());
  dds_qset_prop(qos, "dds.sec.auth.library.init", "init_authentication");
  dds_qset_prop(qos, "dds.sec.auth.library.finalize", "finalize_authentication");
  dds_qset_prop(qos, "dds.sec.auth.identity_ca", file_uri(folder_ / "identity_ca.pem").c_str());
  dds_qset_prop(qos, "dds.sec.auth.identity_certificate", file_uri(folder_ / "identity.pem").c_str());
  dds_qset_prop(qos, "dds.sec.auth.private_key", file_uri(folder_ / "identity.key").c_str());
  dds_qset_prop(qos, "dds.sec.crypto.library.path", plugin("dds_security_crypto").c_str());
  dds_qset_prop(qos, "dds.sec.crypto.library.init", "init_crypto");
  dds_qset_prop(qos, "dds.sec.crypto.library.finalize", "finalize_crypto");
  // The builtin access control (Debian's folder) behind a shim that records who each peer is.
  dds_qset_prop(qos, "dds.sec.access.library.path", NURBSD_DDS_ACCESS_CONTROL);
  dds_qset_prop(qos, "dds.sec.access.library.init", "init_access_control");
  dds_qset_prop(qos, "dds.sec.access.library.finalize", "finalize_access_control");
  dds_qset_prop(qos, "dds.sec.access.permissions_ca", file_uri(folder_ / "permissions_ca.pem").c_str());
  dds_qset_prop(qos, "dds.sec.access.governance", file_uri(folder_ / "governance.p7s").c_str());
  dds_qset_prop(qos, "dds.sec.access.permissions", file_uri(folder_ / "permissions.p7s").c_str());
}

std::string DdsSecurity::describe() const {
  if (!secure()) return "INSECURE (no authentication, access control or encryption)";
  return "identity " + subject_ + " from " + folder_.string();
}

}  // namespace nurbsd::hal
