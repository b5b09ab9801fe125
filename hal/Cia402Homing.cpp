#include "hal/Cia402Homing.hpp"

#include <stdexcept>
#include <thread>

#include <fmt/format.h>

#include "hal/SdoClient.hpp"

namespace nurbsd::hal {

namespace {
constexpr std::uint16_t modes_of_operation = 0x6060, modes_display = 0x6061, statusword = 0x6041;
constexpr std::uint16_t home_offset = 0x607C, homing_method = 0x6098, homing_speeds = 0x6099, homing_acceleration = 0x609A;
constexpr std::uint16_t supported_drive_modes = 0x6502, velocity_actual = 0x606C;
// A homing stopped half-way: how long its drives may take to come to rest before the mode changes.
constexpr auto stop_timeout = std::chrono::seconds(5);
constexpr std::uint32_t supports_homing = 1u << 5;
constexpr std::int8_t homing_mode = 6, csp_mode = 8;
// A drive may show the start bit's effect one SYNC after it went out: "not started" is believed after this.
constexpr auto start_grace = std::chrono::milliseconds(100);
}  // namespace

HomingStatus homing_status(std::uint16_t sw) {
  const bool reached = sw & (1u << 10), attained = sw & (1u << 12), error = sw & (1u << 13);
  if (error) return reached ? HomingStatus::error_stopped : HomingStatus::error_moving;
  if (attained) return reached ? HomingStatus::completed : HomingStatus::attained;
  return reached ? HomingStatus::interrupted : HomingStatus::in_progress;
}

const char* to_string(HomingStatus s) {
  switch (s) {
    case HomingStatus::in_progress: return "homing in progress";
    case HomingStatus::interrupted: return "homing interrupted or not started";
    case HomingStatus::attained: return "homing attained, target not reached";
    case HomingStatus::completed: return "homing completed";
    case HomingStatus::error_moving: return "homing error, the drive still moving";
    case HomingStatus::error_stopped: return "homing error, the drive at rest";
  }
  return "?";
}

Cia402Homing::Cia402Homing(CanOpenMaster& master, const BusConfig& config, Options options)
    : master_(master), config_(config), options_(options) {}

void Cia402Homing::configure(const DriveHoming& d) {
  SdoClient sdo(master_.sdo_bus());
  const std::uint8_t n = node(d);
  if (const auto modes = sdo.upload_value<std::uint32_t>(n, supported_drive_modes, 0); !(modes & supports_homing))
    throw std::runtime_error(fmt::format("node {}: the drive has no homing mode (0x6502 = 0x{:08X})", n, modes));
  sdo.download_value<std::int32_t>(n, home_offset, 0, d.home_offset);
  sdo.download_value<std::int8_t>(n, homing_method, 0, d.method);
  sdo.download_value<std::uint32_t>(n, homing_speeds, 1, d.search_speed);
  sdo.download_value<std::uint32_t>(n, homing_speeds, 2, d.zero_speed);
  sdo.download_value<std::uint32_t>(n, homing_acceleration, 0, d.acceleration);
}

void Cia402Homing::set_mode(const std::vector<DriveHoming>& step, std::int8_t mode) {
  SdoClient sdo(master_.sdo_bus());
  for (const DriveHoming& d : step) sdo.download_value<std::int8_t>(node(d), modes_of_operation, 0, mode);
  const auto until = std::chrono::steady_clock::now() + options_.mode_timeout;
  for (const DriveHoming& d : step) {
    for (;;) {
      const auto shown = sdo.upload_value<std::int8_t>(node(d), modes_display, 0);
      if (shown == mode) break;
      if (std::chrono::steady_clock::now() > until)
        throw std::runtime_error(fmt::format("node {}: 0x6061 shows mode {} {} ms after mode {} was asked", node(d),
                                             shown, options_.mode_timeout.count(), mode));
      std::this_thread::sleep_for(options_.poll);
    }
  }
}

void Cia402Homing::wait_homed(const std::vector<DriveHoming>& step, const std::atomic<bool>* cancel) {
  SdoClient sdo(master_.sdo_bus());
  const auto started = std::chrono::steady_clock::now();
  std::vector<bool> done(step.size(), false);
  for (std::size_t left = step.size(); left > 0;) {
    if (cancel && cancel->load()) throw std::runtime_error("homing cancelled");
    if (master_.has_fault()) throw std::runtime_error("homing stopped by a fault: " + describe(master_.fault()));
    const auto now = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < step.size(); ++i) {
      if (done[i]) continue;
      const HomingStatus s = homing_status(sdo.upload_value<std::uint16_t>(node(step[i]), statusword, 0));
      if (s == HomingStatus::completed) {
        done[i] = true;
        --left;
      } else if (s == HomingStatus::error_moving || s == HomingStatus::error_stopped ||
                 (s == HomingStatus::interrupted && now - started > start_grace)) {
        throw std::runtime_error(fmt::format("node {}: {} (method {})", node(step[i]), to_string(s), step[i].method));
      }
    }
    if (left == 0) break;
    if (now - started > options_.timeout)
      throw std::runtime_error(fmt::format("homing not attained within {} ms", options_.timeout.count()));
    std::this_thread::sleep_for(options_.poll);
  }
}

void Cia402Homing::wait_at_rest(const std::vector<DriveHoming>& step) {
  SdoClient sdo(master_.sdo_bus());
  const auto until = std::chrono::steady_clock::now() + stop_timeout;
  for (const DriveHoming& d : step) {
    while (sdo.upload_value<std::int32_t>(node(d), velocity_actual, 0) != 0) {
      if (std::chrono::steady_clock::now() > until)
        throw std::runtime_error(fmt::format("node {}: still moving {} s after its homing was stopped", node(d),
                                             std::chrono::duration_cast<std::chrono::seconds>(stop_timeout).count()));
      std::this_thread::sleep_for(options_.poll);
    }
  }
}

void Cia402Homing::home(const std::vector<DriveHoming>& step, const std::atomic<bool>* cancel) {
  std::uint64_t mask = 0;
  for (const DriveHoming& d : step) {
    if (d.drive >= config_.drives.size() || d.drive >= 64)
      throw std::invalid_argument(fmt::format("homing: no drive {} on this bus", d.drive));
    mask |= std::uint64_t(1) << d.drive;
  }
  // Answers a timed-out transfer left behind are not this homing's.
  for (CanFrame stale; master_.sdo_bus().receive(stale);) {}
  for (const DriveHoming& d : step) configure(d);
  // The loop holds the other drives and stops watching these for following error before they move.
  master_.request_homing(mask, 0);
  const auto cycle = std::chrono::nanoseconds(std::int64_t(3e9 / config_.cycle_hz));
  std::string failure;
  try {
    set_mode(step, homing_mode);
    master_.request_homing(mask, mask);
    wait_homed(step, cancel);
  } catch (const std::exception& e) {
    failure = e.what();
  }
  master_.request_homing(mask, 0);  // bit 4 falls: a homing still running stops
  std::this_thread::sleep_for(cycle);
  try {
    if (!failure.empty()) wait_at_rest(step);
    set_mode(step, csp_mode);
  } catch (const std::exception& e) {
    if (failure.empty()) failure = e.what();
  }
  // A few cycles in mode 8 with target = actual before the controller takes the drives again.
  std::this_thread::sleep_for(cycle);
  master_.request_homing(0, 0);
  std::this_thread::sleep_for(cycle);
  if (!failure.empty()) throw std::runtime_error(failure);
}

}  // namespace nurbsd::hal
