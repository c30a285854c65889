// `bimanip view DIR [--port N]`: serves the replay page (web/, built into share/bimanip/web beside
// bin/) and the run directory's files on 127.0.0.1 until Ctrl-C or SIGTERM. The page reads the run
// through /run/<file> and what is missing from it through /api/run, so a directory that is
// incomplete or from an older version is named on the page as on the terminal.

#include <httplib.h>
#include <pthread.h>
#include <sys/socket.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>

#include "app/commands.hpp"

namespace bimanip::app {
namespace {

namespace fs = std::filesystem;

struct ViewOptions {
  std::string dir;
  int port = 8080;
};

// What the page needs of a run directory, and what writes it.
struct RunFile {
  const char* name;
  const char* what;
};
constexpr RunFile kRunFiles[] = {
    {"summary.json", "the run's summary"},
    {"events.jsonl", "the processes' and skills' events"},
    {"wrench.csv", "the wrist forces and torques"},
    {"cell.xml", "the cell's MJCF as simulated"},
    {"qpos.csv", "the joint positions at 25 Hz"},
    {"cube.csv", "the cube's stickers and turning layer"},
    {"images.jsonl", "the index of the camera images"},
};

// The files the page cannot do without that `dir` lacks.
nlohmann::json missing_files(const fs::path& dir) {
  nlohmann::json missing = nlohmann::json::array();
  for (const RunFile& f : kRunFiles)
    if (!fs::is_regular_file(dir / f.name)) missing.push_back({{"file", f.name}, {"what", f.what}});
  return missing;
}

std::string missing_message(const fs::path& dir, const nlohmann::json& missing) {
  std::string names;
  for (const auto& m : missing)
    names += (names.empty() ? "" : ", ") + m["file"].get<std::string>() + " (" +
             m["what"].get<std::string>() + ")";
  return "run directory '" + dir.string() + "' has no " + names +
         ": it is incomplete or from a version of bimanip before `bimanip view`; run `bimanip run "
         "--out " +
         dir.string() + "` again";
}

// The built page: $BIMANIP_WEB_DIR, else share/bimanip/web beside the executable's bin/ (the
// build tree and an installed prefix alike).
fs::path web_dir() {
  if (const char* env = std::getenv("BIMANIP_WEB_DIR")) {
    if (!fs::is_regular_file(fs::path(env) / "index.html"))
      throw std::runtime_error(std::string("BIMANIP_WEB_DIR '") + env + "' has no index.html");
    return env;
  }
  const fs::path exe = fs::read_symlink("/proc/self/exe");
  const fs::path dir = exe.parent_path().parent_path() / "share" / "bimanip" / "web";
  if (!fs::is_regular_file(dir / "index.html"))
    throw std::runtime_error("the replay page is not built: no " + (dir / "index.html").string() +
                             " (scripts/setup installs its npm packages, the build makes it; or "
                             "set BIMANIP_WEB_DIR)");
  return dir;
}

int run_view(const ViewOptions& o) {
  const fs::path dir = fs::absolute(o.dir).lexically_normal();
  if (!fs::is_directory(dir))
    throw std::runtime_error("run directory '" + o.dir + "' does not exist");
  const fs::path web = web_dir();
  const nlohmann::json missing = missing_files(dir);
  if (!missing.empty()) std::cerr << "error: " << missing_message(dir, missing) << '\n';

  httplib::Server server;
  // httplib compresses text/* (and JSON, XML) for a browser with brotli at its best quality, about
  // 3 s per MB: a long run's 16 MB wrench.csv took 48 s. The big files go as types it leaves alone,
  // which the page reads as text all the same (and JavaScript's legacy type, still one in HTML).
  const std::pair<const char*, const char*> types[] = {{"wasm", "application/wasm"},
                                                       {"js", "application/x-javascript"},
                                                       {"jsonl", "application/x-ndjson"},
                                                       {"csv", "application/x-csv"},
                                                       {"xml", "application/xml"}};
  for (const auto& [ext, type] : types) server.set_file_extension_and_mimetype_mapping(ext, type);
  // stop() waits for the browser's idle keep-alive connections to time out: 1 s, not httplib's 5.
  server.set_keep_alive_timeout(1);
  // httplib's default SO_REUSEPORT lets a second server bind a port in use and share it; only
  // SO_REUSEADDR (a restart need not wait for the last one's closed connections).
  server.set_socket_options([](int sock) {
    const int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  });
  // The run's files first: the page's own never shadow them.
  server.set_mount_point("/run", dir.string());
  server.set_mount_point("/", web.string());
  server.Get("/api/run", [dir](const httplib::Request&, httplib::Response& res) {
    const nlohmann::json now = missing_files(dir);  // again: a run may still be writing
    nlohmann::json status = {{"dir", dir.string()}, {"missing", now}};
    status["error"] = now.empty() ? nlohmann::json() : nlohmann::json(missing_message(dir, now));
    res.set_header("Cache-Control", "no-store");
    res.set_content(status.dump(), "application/json");
  });
  server.set_post_routing_handler([](const httplib::Request& req, httplib::Response& res) {
    if (req.path.rfind("/run/", 0) == 0 || req.path.rfind("/api/", 0) == 0)
      res.set_header("Cache-Control", "no-store");
  });

  const std::string host = "127.0.0.1";
  const int port = o.port == 0 ? server.bind_to_any_port(host) : o.port;
  if (port < 0 || (o.port != 0 && !server.bind_to_port(host, port)))
    throw std::runtime_error("cannot listen on " + host + ":" + std::to_string(o.port) +
                             " (in use? --port 0 picks a free one)");

  // Ctrl-C and SIGTERM wait in this thread (blocked in all, so the server's threads, started
  // after, never take them) and stop the server; no work happens in a signal handler.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  std::thread listener([&server] { server.listen_after_bind(); });
  std::cout << "bimanip view: " << dir.string() << "\nhttp://" << host << ':' << port << "/\n"
            << std::flush;
  int caught = 0;
  sigwait(&stop_signals, &caught);
  server.stop();
  listener.join();
  std::cout << "bimanip view: stopped (" << (caught == SIGINT ? "SIGINT" : "SIGTERM") << ")\n";
  return 0;
}

}  // namespace

void add_view_command(CLI::App& app) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* sub = app.add_subcommand(
      "view",
      "Replay a run directory in the browser: the cell, the skills, the forces, the images");
  sub->add_option("dir", o->dir, "run directory (bimanip run --out DIR)")->required();
  sub->add_option("--port", o->port, "port on 127.0.0.1 (default 8080; 0: any free port)")
      ->check(CLI::Range(0, 65535));
  on_run(sub, [o] { return run_view(*o); });
}

}  // namespace bimanip::app
