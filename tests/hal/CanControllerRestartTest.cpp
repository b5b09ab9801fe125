// Restarting a CAN controller after bus off: what it says where the kernel cannot do it (these
// machines have no CAN controller; the loopback interface stands in for one that is not CAN).
#include "hal/CanControllerRestart.hpp"

#include <gtest/gtest.h>

namespace nurbsd::hal {
namespace {

TEST(CanControllerRestart, AnInterfaceThatIsNotThereIsNamed) {
  const CanRestartResult r = restart_can_controller("nosuchcan9");
  EXPECT_FALSE(r.restarted);
  EXPECT_EQ(r.message, "nosuchcan9: no such interface");
}

TEST(CanControllerRestart, AnInterfaceWithoutACanControllerIsRefusedWithWhatToDo) {
  const CanRestartResult r = restart_can_controller("lo");
  EXPECT_FALSE(r.restarted);
  EXPECT_EQ(r.message.rfind("lo: ", 0), 0u) << r.message;
  // Without CAP_NET_ADMIN the kernel says so first; with it, lo is no CAN controller.
  const bool explained = r.message.find("CAP_NET_ADMIN") != std::string::npos ||
                         r.message.find("not a CAN controller") != std::string::npos ||
                         r.message.find("ip link set lo type can restart") != std::string::npos;
  EXPECT_TRUE(explained) << r.message;
}

}  // namespace
}  // namespace nurbsd::hal
