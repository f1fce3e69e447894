// HTTP and WebSocket on one port with Boost.Beast (the one file that
// includes it: it compiles slowly). Everything here runs on the network
// thread; the stepping thread reaches it only through asio::post.
//
// Per WebSocket client: at most one write in flight. Pending text (answers,
// a new scene) goes first, then the newest frame if it is newer than the
// last one sent, then the newest stats; older frames and stats are simply
// replaced, so a slow client skips frames and never builds a queue.
#include "serve/server.hpp"

#include <algorithm>
#include <boost/asio.hpp>
#include <boost/beast.hpp>
#include <cstdio>
#include <deque>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

#include "serve/http_rules.hpp"

namespace rheo::serve {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
using ErrorCode = beast::error_code;
using Request = http::request<http::string_body>;
using Response = http::response<http::string_body>;

namespace {
class WsClient;
class HttpConnection;
constexpr std::size_t kMaxTexts = 256;       // unsent text messages per client before it is dropped
constexpr double kStatsInterval = 0.2;       // s between stats messages per client
constexpr std::size_t kMinSendBuffer = std::size_t{32} * 1024;  // bytes, kernel send buffer of a WebSocket
}  // namespace

struct Server::Impl {
  Impl(Session& s, const ServerOptions& o) : session(s), options(o), acceptor(ioc) {}

  void accept();
  void upgrade(tcp::socket socket, const Request& request);
  void onFrame();
  void broadcast(const std::string& message);
  void recordLatency(double seconds);
  std::string statsFor(const Snapshot& snapshot);
  void dropped(const std::shared_ptr<WsClient>& client);

  Session& session;
  ServerOptions options;
  asio::io_context ioc{1};
  tcp::acceptor acceptor;
  std::vector<std::string> origins;
  std::set<std::shared_ptr<WsClient>> clients;
  std::vector<std::weak_ptr<HttpConnection>> http;
  int nextClient = 0;
  std::atomic<bool> framePosted{false};
  SlidingWindow latency{1.0};
  rt::LatencyHistogram allLatency;  // s, every frame of the run
  std::uint64_t accepted = 0, frames = 0;
  std::thread thread;
};

namespace {

double now() { return steadySeconds(); }

/// One WebSocket client.
class WsClient : public std::enable_shared_from_this<WsClient> {
 public:
  WsClient(tcp::socket socket, Server::Impl& server, int id) : ws_(std::move(socket)), server_(server), id_(id) {}

  void accept(const Request& request) {  // Beast builds its response from it at once
    beast::get_lowest_layer(ws_).expires_never();
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.set_option(websocket::stream_base::decorator(
        [](websocket::response_type& res) { res.set(http::field::server, "rheo"); }));
    ws_.read_message_max(kMaxFrameBytes);
    ws_.async_accept(request, [self = shared_from_this()](ErrorCode ec) { self->onAccept(ec); });
  }

  /// Offers the newest snapshot: sent when the socket is free, else replaced.
  void offer(const std::shared_ptr<const Snapshot>& snap) {
    if (!open_) return;
    if (snap->sceneSerial != sceneSerial_) {
      texts_.push_back(server_.session.sceneMessage(*snap));
      sceneSerial_ = snap->sceneSerial;
    }
    frame_ = snap;
    if (now() - lastStats_ >= kStatsInterval) {
      stats_ = server_.statsFor(*snap);
      lastStats_ = now();
    }
    pump();
  }

  void sendText(std::string message) {
    if (!open_) return;
    if (texts_.size() >= kMaxTexts) {
      close(websocket::close_code::policy_error, "too many unread messages");
      return;
    }
    texts_.push_back(std::move(message));
    pump();
  }

  void close(websocket::close_code code, const char* reason) {
    if (closing_ || !open_) return;
    closing_ = true;
    closeReason_ = websocket::close_reason(code, reason);
    if (!writing_) startClose();
  }

 private:
  void onAccept(ErrorCode ec) {
    if (ec) return;
    open_ = true;
    // A small kernel send buffer (a few frames): the kernel must not hold a
    // queue of old frames for a slow client either; what does not fit waits
    // here as the one latest frame.
    const std::size_t frameBytes = server_.session.latest()->frame.size();
    ErrorCode ignored;
    beast::get_lowest_layer(ws_).socket().set_option(
        asio::socket_base::send_buffer_size(static_cast<int>(std::max(kMinSendBuffer, frameBytes))),
        ignored);
    server_.clients.insert(shared_from_this());
    server_.session.setWatchers(static_cast<int>(server_.clients.size()));
    ++server_.accepted;
    const auto snap = server_.session.latest();
    texts_.push_back(server_.session.sceneMessage(*snap));
    sceneSerial_ = snap->sceneSerial;
    sentSerial_ = snap->serial;
    read();
    pump();
  }

  void read() {
    ws_.async_read(in_, [self = shared_from_this()](ErrorCode ec, std::size_t) { self->onRead(ec); });
  }

  void onRead(ErrorCode ec) {
    if (ec) return gone();
    if (!ws_.got_text()) {
      sendText(errorJson("binary messages are not accepted; send JSON text"));
    } else {
      handle(beast::buffers_to_string(in_.data()));
    }
    in_.consume(in_.size());
    read();
  }

  void handle(const std::string& text) {
    auto command = parseCommand(text, server_.session.model().vertexCount());
    if (!command) return sendText(errorJson(command.error().message));
    std::weak_ptr<WsClient> weak = weak_from_this();
    asio::io_context& ioc = server_.ioc;
    auto reply = [weak, &ioc](std::string message) {
      asio::post(ioc, [weak, m = std::move(message)]() mutable {
        if (auto self = weak.lock()) self->sendText(std::move(m));
      });
    };
    if (!server_.session.submit(id_, *command, reply))
      sendText(errorJson(std::string(typeName(command->type)) + ": too many commands queued; slow down"));
  }

  void pump() {
    if (writing_ || !open_) return;
    if (closing_) return startClose();
    if (!texts_.empty()) {
      current_ = std::move(texts_.front());
      texts_.pop_front();
      writeText();
    } else if (frame_ && frame_->serial > sentSerial_) {
      sending_ = frame_;
      writing_ = true;
      ws_.binary(true);
      ws_.async_write(asio::buffer(sending_->frame),
                      [self = shared_from_this()](ErrorCode ec, std::size_t) { self->onWrote(ec, true); });
    } else if (!stats_.empty()) {
      current_ = std::move(stats_);
      stats_.clear();
      writeText();
    }
  }

  void writeText() {
    writing_ = true;
    ws_.text(true);
    ws_.async_write(asio::buffer(current_),
                    [self = shared_from_this()](ErrorCode ec, std::size_t) { self->onWrote(ec, false); });
  }

  void onWrote(ErrorCode ec, bool frame) {
    writing_ = false;
    if (ec) return;  // the pending read fails too and cleans up
    if (frame) {
      server_.recordLatency(now() - sending_->wallTime);
      sentSerial_ = sending_->serial;
      sending_.reset();
    }
    pump();
  }

  void startClose() {
    if (closeStarted_) return;
    closeStarted_ = true;
    ws_.async_close(closeReason_, [self = shared_from_this()](ErrorCode) {});
  }

  void gone() {
    if (!open_) return;
    open_ = false;
    server_.dropped(shared_from_this());
    server_.session.clientGone(id_);
  }

  websocket::stream<beast::tcp_stream> ws_;
  Server::Impl& server_;
  int id_;
  beast::flat_buffer in_;
  std::deque<std::string> texts_;
  std::string current_, stats_;
  std::shared_ptr<const Snapshot> frame_, sending_;
  std::uint64_t sentSerial_ = 0, sceneSerial_ = 0;
  double lastStats_ = 0.0;
  bool open_ = false, writing_ = false, closing_ = false, closeStarted_ = false;
  websocket::close_reason closeReason_;
};

Response makeResponse(http::status status, unsigned version, bool keepAlive, std::string_view type, std::string body) {
  Response res{status, version};
  res.set(http::field::server, "rheo");
  res.set(http::field::content_type, std::string(type));
  res.set(http::field::cache_control, "no-store");
  res.set("X-Content-Type-Options", "nosniff");
  res.keep_alive(keepAlive);
  res.body() = std::move(body);
  res.prepare_payload();
  return res;
}

/// A one-line text/plain answer after which the connection closes.
Response plain(http::status status, unsigned version, const std::string& text) {
  return makeResponse(status, version, false, "text/plain", text + "\n");
}

/// One HTTP connection: static files, /api/state, or the upgrade to /ws.
class HttpConnection : public std::enable_shared_from_this<HttpConnection> {
 public:
  HttpConnection(tcp::socket socket, Server::Impl& server) : stream_(std::move(socket)), server_(server) {}

  void read() {
    parser_.emplace();
    parser_->body_limit(kMaxMessageBytes);
    parser_->header_limit(16 * 1024);
    stream_.expires_after(std::chrono::seconds(30));
    http::async_read(stream_, buffer_, *parser_,
                     [self = shared_from_this()](ErrorCode ec, std::size_t) { self->onRead(ec); });
  }

  void respond(Response res) {
    auto held = std::make_shared<Response>(std::move(res));
    stream_.expires_after(std::chrono::seconds(30));
    http::async_write(stream_, *held, [self = shared_from_this(), held](ErrorCode ec, std::size_t) {
      if (ec || !held->keep_alive()) {
        ErrorCode ignored;
        self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
        return;
      }
      self->read();
    });
  }

  void close() {
    ErrorCode ignored;
    stream_.socket().close(ignored);
  }

 private:
  void onRead(ErrorCode ec) {
    if (ec == http::error::end_of_stream || ec == beast::error::timeout || ec == asio::error::operation_aborted)
      return close();
    if (ec) {
      const bool big = ec == http::error::body_limit || ec == http::error::header_limit;
      return respond(plain(big ? http::status::payload_too_large : http::status::bad_request, 11, ec.message()));
    }
    Request req = parser_->release();
    const std::string_view full(req.target().data(), req.target().size());
    const std::string target(full.substr(0, full.find('?')));
    if (websocket::is_upgrade(req)) return upgrade(std::move(req), target);
    if (req.method() != http::verb::get && req.method() != http::verb::head)
      return respond(plain(http::status::method_not_allowed, req.version(), "GET only"));
    if (target == "/api/state") return apiState(req);
    serveFile(req);
  }

  void upgrade(Request req, const std::string& target) {
    const std::string origin(req[http::field::origin]);
    auto refuse = [&](http::status status, const std::string& why) { respond(plain(status, req.version(), why)); };
    if (target != "/ws") return refuse(http::status::not_found, "WebSocket only at /ws");
    if (!originAllowed(origin, server_.origins)) return refuse(http::status::forbidden, "origin " + origin + " not allowed");
    if (server_.clients.size() >= server_.options.maxClients) return refuse(http::status::service_unavailable, "too many clients");
    server_.upgrade(stream_.release_socket(), req);
  }

  void apiState(const Request& req) {
    Command query;
    query.type = CommandType::Query;
    const unsigned version = req.version();
    const bool keepAlive = req.keep_alive(), head = req.method() == http::verb::head;
    asio::io_context& ioc = server_.ioc;
    auto reply = [self = shared_from_this(), &ioc, version, keepAlive, head](std::string json) {
      asio::post(ioc, [self, json = std::move(json), version, keepAlive, head]() mutable {
        Response res = makeResponse(http::status::ok, version, keepAlive, "application/json", std::move(json));
        if (head) res.body().clear();
        self->respond(std::move(res));
      });
    };
    if (!server_.session.submit(-1, query, reply))
      respond(plain(http::status::service_unavailable, version, "busy"));
  }

  void serveFile(const Request& req) {
    const std::string_view target(req.target().data(), req.target().size());
    const auto file = server_.options.webRoot.empty() ? std::nullopt : resolveStatic(server_.options.webRoot, target);
    std::ifstream in;
    if (file) in.open(*file, std::ios::binary);
    if (!file || !in) return respond(plain(http::status::not_found, req.version(), "not found"));
    std::string body{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (req.method() == http::verb::head) body.clear();
    respond(makeResponse(http::status::ok, req.version(), req.keep_alive(), contentType(*file), std::move(body)));
  }

  beast::tcp_stream stream_;
  Server::Impl& server_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
};

}  // namespace

void Server::Impl::accept() {
  acceptor.async_accept([this](ErrorCode ec, tcp::socket socket) {
    if (ec) return;  // closed at stop()
    socket.set_option(tcp::no_delay(true), ec);
    auto connection = std::make_shared<HttpConnection>(std::move(socket), *this);
    std::erase_if(http, [](const auto& w) { return w.expired(); });
    http.push_back(connection);
    connection->read();
    accept();
  });
}

void Server::Impl::upgrade(tcp::socket socket, const Request& request) {
  std::make_shared<WsClient>(std::move(socket), *this, nextClient++)->accept(request);
}

void Server::Impl::onFrame() {
  framePosted.store(false);
  const auto snap = session.latest();
  for (const auto& c : std::vector<std::shared_ptr<WsClient>>(clients.begin(), clients.end())) c->offer(snap);
}

void Server::Impl::broadcast(const std::string& message) {
  for (const auto& c : std::vector<std::shared_ptr<WsClient>>(clients.begin(), clients.end())) c->sendText(message);
}

void Server::Impl::recordLatency(double seconds) {
  latency.add(now(), seconds);
  ++frames;
  allLatency.add(seconds);
}

std::string Server::Impl::statsFor(const Snapshot& snapshot) {
  StatsReport s = snapshot.stats;
  latency.trim(now());
  s.frameLatencyP99Ms = 1e3 * latency.quantile(0.99);
  s.clients = static_cast<int>(clients.size());
  return statsJson(s);
}

void Server::Impl::dropped(const std::shared_ptr<WsClient>& client) {
  clients.erase(client);
  session.setWatchers(static_cast<int>(clients.size()));
}

Server::Server(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Server::~Server() {
  try {
    stop();
  } catch (const std::exception& e) {  // posting or joining failed: nothing is left to stop cleanly
    std::fprintf(stderr, "rheo: stopping the live-view server: %s\n", e.what());
  }
}

Result<std::unique_ptr<Server>> Server::listen(Session& session, const ServerOptions& options) {
  auto impl = std::make_unique<Impl>(session, options);
  const std::string where = options.bind + ":" + std::to_string(options.port);
  ErrorCode ec;
  const auto address = asio::ip::make_address(options.bind == "localhost" ? "127.0.0.1" : options.bind, ec);
  if (ec) return Error{"--bind " + options.bind + ": not an IP address"};
  const tcp::endpoint endpoint(address, static_cast<unsigned short>(options.port));
  impl->acceptor.open(endpoint.protocol(), ec);
  if (!ec) impl->acceptor.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) impl->acceptor.bind(endpoint, ec);
  if (!ec) impl->acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) return Error{"cannot listen on " + where + ": " + ec.message()};
  impl->origins = allowedOrigins(options.bind, impl->acceptor.local_endpoint().port());
  Impl* raw = impl.get();
  session.onPublish([raw] {
    if (!raw->framePosted.exchange(true)) asio::post(raw->ioc, [raw] { raw->onFrame(); });
  });
  session.onBroadcast([raw](std::string message) {
    asio::post(raw->ioc, [raw, m = std::move(message)] { raw->broadcast(m); });
  });
  return std::unique_ptr<Server>(new Server(std::move(impl)));
}

unsigned Server::port() const { return impl_->acceptor.local_endpoint().port(); }

void Server::start() {
  impl_->accept();
  impl_->thread = std::thread([impl = impl_.get()] { impl->ioc.run(); });
}

void Server::stop() {
  Impl& s = *impl_;
  if (!s.thread.joinable()) return;
  asio::post(s.ioc, [&s] {
    ErrorCode ignored;
    s.acceptor.close(ignored);
    for (const auto& w : s.http)
      if (auto c = w.lock()) c->close();
    for (const auto& c : s.clients) c->close(websocket::close_code::going_away, "server stopping");
  });
  asio::steady_timer deadline(s.ioc, std::chrono::milliseconds(500));  // time for the close handshakes
  deadline.async_wait([&s](ErrorCode) { s.ioc.stop(); });
  s.thread.join();
}

ServerSummary Server::summary() const {
  const rt::LatencyHistogram& h = impl_->allLatency;
  return {impl_->accepted, impl_->frames, 1e3 * h.percentile(0.5), 1e3 * h.percentile(0.99), 1e3 * h.max()};
}

}  // namespace rheo::serve
