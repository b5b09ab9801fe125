#pragma once
// The socket side of nurbsd-web, on Boost.Beast: one thread per connection (a pendant has a
// few browsers, not thousands; at most max_connections), HTTP/1.1 keep-alive, bodies and
// headers bounded by the parser, and /api/events as a server-sent event stream fed by the
// StatusHub: each DDS status sample goes out as it arrives, nothing is polled.
#include <atomic>
#include <cstdint>
#include <string>
#include <thread>

#include "tools/nurbsd-web/PendantApi.hpp"
#include "tools/nurbsd-web/StatusHub.hpp"

namespace nurbsd::web {

class HttpServer {
 public:
  static constexpr int max_connections = 64;

  // Binds at once; throws std::runtime_error saying why it cannot.
  HttpServer(const std::string& address, std::uint16_t port, PendantApi& api, StatusHub& hub);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  std::uint16_t port() const { return port_; }
  // Accepts until stop(); returns then.
  void run();
  void stop();

 private:
  struct Impl;
  Impl* impl_;
  std::uint16_t port_ = 0;
};

}  // namespace nurbsd::web
