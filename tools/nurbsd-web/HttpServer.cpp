#include "tools/nurbsd-web/HttpServer.hpp"

#include <sys/socket.h>
#include <sys/time.h>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <spdlog/spdlog.h>

namespace nurbsd::web {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = asio::ip::tcp;

namespace {

constexpr std::size_t max_header_bytes = 8192;
constexpr auto heartbeat = std::chrono::milliseconds(1000);

void set_timeouts(tcp::socket& socket, int seconds) {
  timeval tv{seconds, 0};
  ::setsockopt(socket.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  ::setsockopt(socket.native_handle(), SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
}

HttpRequest to_request(const http::request<http::string_body>& r) {
  HttpRequest out{std::string(r.method_string()), std::string(r.target()), {}, r.body()};
  for (const auto& field : r) {
    std::string name(field.name_string());
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    out.headers[name] = std::string(field.value());
  }
  return out;
}

void write_response(tcp::socket& socket, const HttpResponse& res, bool keep_alive, unsigned version,
                    beast::error_code& ec) {
  http::response<http::string_body> out{static_cast<http::status>(res.status), version};
  out.set(http::field::server, "nurbsd-web");
  out.set(http::field::content_type, res.content_type);
  out.set("X-Content-Type-Options", "nosniff");
  for (const auto& [name, value] : res.headers) out.set(name, value);
  out.keep_alive(keep_alive);
  out.body() = res.body;
  out.prepare_payload();
  http::write(socket, out, ec);
}

// The status stream: events until the browser goes away (a write fails) or the server stops.
void stream_events(tcp::socket& socket, StatusHub& hub, const std::atomic<bool>& stopping, unsigned version) {
  http::response<http::empty_body> head{http::status::ok, version};
  head.set(http::field::server, "nurbsd-web");
  head.set(http::field::content_type, "text/event-stream");
  head.set(http::field::cache_control, "no-cache");
  head.keep_alive(false);
  http::response_serializer<http::empty_body> serializer{head};
  beast::error_code ec;
  http::write_header(socket, serializer, ec);
  if (ec) return;
  const auto subscription = hub.subscribe();
  std::string out = "retry: 1000\n\n";
  while (!stopping.load()) {
    for (const std::string& event : subscription->wait(heartbeat)) out += "data: " + event + "\n\n";
    if (out.empty()) out = ": alive\n\n";  // a comment, so a dead browser is noticed
    asio::write(socket, asio::buffer(out), ec);
    if (ec) return;
    out.clear();
  }
}

}  // namespace

struct HttpServer::Impl {
  PendantApi& api;
  StatusHub& hub;
  asio::io_context io;
  tcp::acceptor acceptor{io};
  std::atomic<bool> stopping{false};
  std::atomic<int> connections{0};

  Impl(PendantApi& a, StatusHub& h) : api(a), hub(h) {}

  void serve(tcp::socket socket) {
    set_timeouts(socket, 30);
    beast::flat_buffer buffer;
    beast::error_code ec;
    for (;;) {
      http::request_parser<http::string_body> parser;
      parser.header_limit(max_header_bytes);
      parser.body_limit(PendantApi::max_body_bytes);
      http::read(socket, buffer, parser, ec);
      if (ec == http::error::body_limit) {
        write_response(socket,
                       PendantApi::error(413, "body too large: at most " +
                                                  std::to_string(PendantApi::max_body_bytes) + " bytes"),
                       false, 11, ec);
        break;
      }
      if (ec == http::error::header_limit) {
        write_response(socket, PendantApi::error(431, "headers too large"), false, 11, ec);
        break;
      }
      if (ec == http::error::end_of_stream || ec) {
        if (ec && ec != http::error::end_of_stream && ec != asio::error::connection_reset &&
            ec != asio::error::would_block && ec != asio::error::timed_out)
          write_response(socket, PendantApi::error(400, "malformed HTTP: " + ec.message()), false, 11, ec);
        break;
      }
      const auto& raw = parser.get();
      const HttpRequest request = to_request(raw);
      if (request.target == "/api/events" || request.target.rfind("/api/events?", 0) == 0) {
        if (auto refused = api.refuse_stream(request)) {
          write_response(socket, *refused, false, raw.version(), ec);
        } else {
          set_timeouts(socket, 5);  // a browser that stops reading is dropped, not waited for
          stream_events(socket, hub, stopping, raw.version());
        }
        break;
      }
      HttpResponse response;
      try {
        response = api.handle(request);
      } catch (const std::exception& e) {
        spdlog::error("{} {}: {}", request.method, request.target, e.what());
        response = PendantApi::error(500, e.what());
      }
      write_response(socket, response, raw.keep_alive(), raw.version(), ec);
      if (ec || !raw.keep_alive()) break;
    }
    socket.shutdown(tcp::socket::shutdown_both, ec);
  }
};

HttpServer::HttpServer(const std::string& address, std::uint16_t port, PendantApi& api, StatusHub& hub)
    : impl_(new Impl(api, hub)) {
  beast::error_code ec;
  const auto ip = asio::ip::make_address(address, ec);
  if (ec) throw std::runtime_error("bad address '" + address + "': " + ec.message());
  const tcp::endpoint endpoint{ip, port};
  impl_->acceptor.open(endpoint.protocol(), ec);
  if (!ec) impl_->acceptor.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) impl_->acceptor.bind(endpoint, ec);
  if (!ec) impl_->acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot listen on {}:{}: {}", address, port, ec.message()));
  port_ = impl_->acceptor.local_endpoint().port();
}

HttpServer::~HttpServer() {
  stop();
  // Connection threads are detached and hold the Impl: streams see `stopping` within a heartbeat;
  // an idle keep-alive connection may sit in its read timeout, and then the Impl is left to exit.
  const auto deadline = std::chrono::steady_clock::now() + 2 * heartbeat;
  while (impl_->connections.load() > 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (impl_->connections.load() == 0) delete impl_;
}

void HttpServer::run() {
  while (!impl_->stopping.load()) {
    tcp::socket socket{impl_->io};
    beast::error_code ec;
    impl_->acceptor.accept(socket, ec);
    if (impl_->stopping.load()) break;
    if (ec) continue;
    if (impl_->connections.load() >= max_connections) {
      write_response(socket, PendantApi::error(503, "too many connections"), false, 11, ec);
      continue;
    }
    impl_->connections.fetch_add(1);
    std::thread([impl = impl_, s = std::move(socket)]() mutable {
      impl->serve(std::move(s));
      impl->connections.fetch_sub(1);
    }).detach();
  }
}

void HttpServer::stop() {
  if (impl_->stopping.exchange(true)) return;
  // Wakes the blocking accept() in run() (closing the descriptor under it would not).
  ::shutdown(impl_->acceptor.native_handle(), SHUT_RDWR);
}

}  // namespace nurbsd::web
