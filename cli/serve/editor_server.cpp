#include "cli/serve/editor_server.h"

#include <httplib.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <semaphore>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli/glsl_json.h"
#include "cli/serve/confined_path.h"
#include "cli/serve/cpu_jobs.h"
#include "cli/serve/library_files.h"
#include "cli/serve/probe_requests.h"
#include "proctex/base/atomic_file.h"
#include "proctex/base/error.h"

namespace proctex::cli::serve {

namespace fs = std::filesystem;
using httplib::Request;
using httplib::Response;

namespace {

void send_error(Response& res, int status, const std::string& message) {
  res.status = status;
  res.set_content(nlohmann::json{{"error", message}}.dump(), "application/json");
}

// The Host values a browser sends for this server; anything else is a rebinding attempt.
std::set<std::string> allowed_hosts(const ServeOptions& options, int port) {
  const std::string p = ":" + std::to_string(port);
  std::set<std::string> hosts = {"127.0.0.1" + p, "localhost" + p, "[::1]" + p};
  if (options.host != "127.0.0.1" && options.host != "0.0.0.0" && options.host != "::")
    hosts.insert((options.host.find(':') != std::string::npos ? "[" + options.host + "]" : options.host) + p);
  return hosts;
}

// The source of a compile request: the body itself, or the "source" of a JSON body.
bool request_source(const Request& req, std::string& source, std::string& why) {
  const std::string type = req.get_header_value("Content-Type");
  if (type.rfind("application/json", 0) != 0) {
    source = req.body;
    return true;
  }
  const nlohmann::json body = nlohmann::json::parse(req.body, nullptr, false);
  if (body.is_discarded() || !body.is_object() || !body.contains("source") || !body["source"].is_string()) {
    why = "the JSON body must be an object with a string \"source\"";
    return false;
  }
  source = body["source"].get<std::string>();
  return true;
}

class Server {
 public:
  explicit Server(const ServeOptions& options)
      : options_(options), root_(fs::canonical(options.root)), executable_(fs::read_symlink("/proc/self/exe")) {
    char pattern[] = "/tmp/proctex-serve-XXXXXX";
    if (!mkdtemp(pattern)) throw UserError("cannot make a temporary directory for render jobs");
    work_dir_ = pattern;
  }
  ~Server() {
    std::error_code ec;
    fs::remove_all(work_dir_, ec);
  }

  void run(const std::function<void(int)>& on_ready);

 private:
  void routes();
  httplib::Server::HandlerResponse check(const Request& req, Response& res) const;
  void cpu_job(const std::string& command, const Request& req, Response& res);
  void save(const Request& req, Response& res);
  void send_image(const Request& req, Response& res);

  ServeOptions options_;
  fs::path root_, executable_, work_dir_;
  httplib::Server http_;
  std::set<std::string> hosts_, origins_;
  std::counting_semaphore<16> jobs_{2};
  std::binary_semaphore images_{1};
  int listen_socket_ = -1;
};

httplib::Server::HandlerResponse Server::check(const Request& req, Response& res) const {
  if (!hosts_.count(req.get_header_value("Host"))) {
    send_error(res, 403, "this server answers only requests for its own host name (Host: " +
                             req.get_header_value("Host").substr(0, 100) + ")");
    return httplib::Server::HandlerResponse::Handled;
  }
  if (req.has_header("Origin") && !origins_.count(req.get_header_value("Origin"))) {
    send_error(res, 403, "cross-origin requests are refused (Origin: " + req.get_header_value("Origin").substr(0, 100) + ")");
    return httplib::Server::HandlerResponse::Handled;
  }
  return httplib::Server::HandlerResponse::Unhandled;
}

void Server::cpu_job(const std::string& command, const Request& req, Response& res) {
  const nlohmann::json body = nlohmann::json::parse(req.body, nullptr, false);
  if (body.is_discarded()) return send_error(res, 400, "the body is not valid JSON");
  // At most two CPU jobs at a time; a request that waits too long is told to come back.
  if (!jobs_.try_acquire_for(std::chrono::seconds(30)))
    return send_error(res, 503, "the server is busy with other renders; try again");
  JobResult result;
  try {
    result = run_cpu_job(command, body, executable_, work_dir_, root_, JobLimits{});
  } catch (const std::exception& e) {
    result.status = 500;
    result.error = e.what();
  }
  jobs_.release();
  if (!result.ok) return send_error(res, result.status, result.error);
  res.set_content(result.png, "image/png");
}

// An image of the library as the preview binds it (library_files.h), its size and level in headers.
void Server::send_image(const Request& req, Response& res) {
  std::string why;
  const std::string relative = req.get_param_value("path");
  const auto path = confine(root_, relative, why);
  if (!path) return send_error(res, 400, relative.substr(0, 200) + ": " + why);
  std::string ext = path->extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  std::error_code ec;
  if (!fs::is_regular_file(*path, ec) || !image_extensions().count(ext)) return send_error(res, 404, relative + ": no such image");
  // Images are decoded one at a time: a big one takes its memory once.
  if (!images_.try_acquire_for(std::chrono::seconds(30))) return send_error(res, 503, "the server is busy; try again");
  try {
    const PreviewImage image = preview_image(*path, work_dir_);
    images_.release();
    res.set_header("X-Image-Size", std::to_string(image.width) + "x" + std::to_string(image.height));
    res.set_header("X-Image-Level", std::to_string(image.level));
    res.set_content(image.png, "image/png");
  } catch (const std::exception& e) {
    images_.release();
    std::string message = e.what();
    // The error names the file by its place under the root, as the request did.
    for (std::size_t at; (at = message.find(path->string())) != std::string::npos;) message.replace(at, path->string().size(), relative);
    send_error(res, 422, message);
  }
}

void Server::save(const Request& req, Response& res) {
  if (!options_.allow_write) return send_error(res, 403, "saving is off: start proctex serve with --allow-write");
  const nlohmann::json body = nlohmann::json::parse(req.body, nullptr, false);
  if (body.is_discarded() || !body.is_object() || !body.contains("path") || !body["path"].is_string() ||
      !body.contains("source") || !body["source"].is_string())
    return send_error(res, 400, "the body must be JSON {\"path\": ..., \"source\": ...}");
  std::string why;
  const std::string relative = body["path"];
  const auto path = confine(root_, relative, why);
  if (!path) return send_error(res, 400, relative.substr(0, 200) + ": " + why);
  if (path->extension() != ".ptl") return send_error(res, 400, relative + ": only .ptl files can be saved");
  if (!fs::is_directory(path->parent_path())) return send_error(res, 400, relative + ": no such directory");
  try {
    write_file_atomically(*path, [&](const fs::path& temp) {
      std::ofstream out(temp, std::ios::binary);
      out << body["source"].get<std::string>();
      if (!out.flush()) throw UserError(relative + ": cannot write");
    });
  } catch (const std::exception& e) {
    return send_error(res, 500, e.what());
  }
  res.set_content(nlohmann::json{{"saved", relative}}.dump(), "application/json");
}

void Server::routes() {
  // Debian's cpp-httplib is built with a listen backlog of 5, so a burst of connections would
  // be reset; the socket is remembered here and its backlog raised once it listens.
  http_.set_socket_options([this](socket_t sock) {
    httplib::default_socket_options(sock);
    listen_socket_ = sock;
  });
  http_.set_payload_max_length(options_.max_body);
  http_.set_read_timeout(10, 0);
  http_.set_write_timeout(10, 0);
  http_.new_task_queue = [this] { return new httplib::ThreadPool(static_cast<std::size_t>(options_.threads)); };
  http_.set_pre_routing_handler([this](const Request& req, Response& res) { return check(req, res); });
  http_.set_exception_handler([](const Request&, Response& res, std::exception_ptr e) {
    std::string what = "internal error";
    try {
      if (e) std::rethrow_exception(e);
    } catch (const std::exception& ex) {
      what = ex.what();
    } catch (...) {
    }
    send_error(res, 500, what);
  });
  if (!options_.web_dir.empty() && fs::is_directory(options_.web_dir)) http_.set_mount_point("/", options_.web_dir.string());
  else
    http_.Get("/", [](const Request&, Response& res) {
      send_error(res, 404, "the editor page is not built: run scripts/setup (it bundles web/ with npm)");
    });
  http_.Get("/api/textures", [this](const Request&, Response& res) {
    res.set_content(list_files(root_, texture_extensions()).dump(), "application/json");
  });
  http_.Get("/api/images", [this](const Request&, Response& res) {
    res.set_content(list_files(root_, image_extensions()).dump(), "application/json");
  });
  http_.Get("/api/image", [this](const Request& req, Response& res) { send_image(req, res); });
  http_.Get("/api/texture", [this](const Request& req, Response& res) {
    std::string why;
    const std::string relative = req.get_param_value("path");
    const auto path = confine(root_, relative, why);
    if (!path) return send_error(res, 400, relative.substr(0, 200) + ": " + why);
    std::error_code ec;
    if (!fs::is_regular_file(*path, ec) || !texture_extensions().count(path->extension().string()))
      return send_error(res, 404, relative + ": no such texture");
    if (fs::file_size(*path, ec) > options_.max_body) return send_error(res, 413, relative + ": too large");
    std::ifstream in(*path, std::ios::binary);
    res.set_content(std::string(std::istreambuf_iterator<char>(in), {}), "text/plain; charset=utf-8");
  });
  http_.Post("/api/compile", [](const Request& req, Response& res) {
    std::string source, why;
    if (!request_source(req, source, why)) return send_error(res, 400, why);
    // With "show": the texture with a variable shown as its colour (probe_requests.h).
    if (req.get_header_value("Content-Type").rfind("application/json", 0) == 0) {
      const nlohmann::json body = nlohmann::json::parse(req.body, nullptr, false);
      if (body.contains("show") && body["show"].is_string() && !body["show"].get<std::string>().empty()) {
        try {
          return res.set_content(compile_shown(source, body["show"]).dump(), "application/json");
        } catch (const std::invalid_argument& e) {
          return send_error(res, 400, e.what());
        }
      }
    }
    glsl::EmitOptions options;
    options.max_iterations = 100'000;  // a preview must not stall the browser's GPU
    res.set_content(compile_to_json(source, "texture.ptl", options).dump(), "application/json");
  });
  http_.Post("/api/value", [this](const Request& req, Response& res) {
    const nlohmann::json body = nlohmann::json::parse(req.body, nullptr, false);
    if (body.is_discarded()) return send_error(res, 400, "the body is not valid JSON");
    try {
      res.set_content(value_at(body, root_).dump(), "application/json");
    } catch (const std::invalid_argument& e) {
      send_error(res, 400, e.what());
    } catch (const UserError& e) {
      send_error(res, 422, e.what());
    }
  });
  http_.Post("/api/render", [this](const Request& req, Response& res) { cpu_job("render", req, res); });
  http_.Post("/api/bake", [this](const Request& req, Response& res) { cpu_job("bake", req, res); });
  http_.Post("/api/save", [this](const Request& req, Response& res) { save(req, res); });
}

void Server::run(const std::function<void(int)>& on_ready) {
  routes();
  int port = options_.port;
  if (port == 0) port = http_.bind_to_any_port(options_.host);
  else if (!http_.bind_to_port(options_.host, port)) port = -1;
  if (port <= 0)
    throw UserError("cannot listen on " + options_.host + ":" + std::to_string(options_.port) +
                    " (is another server using the port?)");
  if (listen_socket_ >= 0) ::listen(listen_socket_, SOMAXCONN);  // Linux updates the backlog
  hosts_ = allowed_hosts(options_, port);
  for (const std::string& host : hosts_) origins_.insert("http://" + host);
  // SIGINT and SIGTERM stop the server from a thread of its own (a signal handler may not).
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  std::thread stopper([&] {
    int signal = 0;
    sigwait(&stop_signals, &signal);
    http_.stop();
  });
  on_ready(port);
  http_.listen_after_bind();
  pthread_kill(stopper.native_handle(), SIGTERM);  // when listen ended for another reason
  stopper.join();
}

}  // namespace

void serve(const ServeOptions& options, const std::function<void(int port)>& on_ready) {
  if (!fs::is_directory(options.root)) throw UserError(options.root.string() + ": --root must be a directory");
  Server server(options);
  server.run(on_ready);
}

}  // namespace proctex::cli::serve
