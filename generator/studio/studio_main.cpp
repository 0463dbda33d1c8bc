// `glassgen studio` (studio.h): options, the listening socket, the tabs'
// reaper and a clean stop on SIGINT/SIGTERM.
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <pthread.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include <httplib.h>

#include "server.h"
#include "sessions.h"
#include "studio.h"
#include "util/error.h"
#include "util/parse.h"

namespace glassgen::studio {
namespace {

std::string TempRoot() {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/glassgen-studio-XXXXXX";
  if (!mkdtemp(pattern.data())) throw InputError("TMPDIR: cannot create the studio's folder in " + pattern);
  return pattern;
}

// Opens the desktop's browser; the URL is printed either way. xdg-open runs
// in a grandchild, so no zombie is left behind.
void OpenBrowser(const std::string& url, std::ostream& err) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (fork() == 0) execlp("xdg-open", "xdg-open", url.c_str(), static_cast<char*>(nullptr));
    _exit(0);
  }
  if (pid < 0) err << "glassgen: studio: --open: cannot start xdg-open; open " << url << "\n";
  else waitpid(pid, nullptr, 0);
}

}  // namespace

StudioOptions ParseStudioOptions(const std::vector<std::string>& args) {
  StudioOptions o;
  for (size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    auto value = [&]() -> std::string {
      if (k + 1 >= args.size()) throw InputError(a + ": needs a value");
      return args[++k];
    };
    if (a == "--port") {
      const int64_t p = ParseInt("--port", value());
      if (p < 0 || p > 65535) throw InputError("--port: must be in [0, 65535] (0: any free port)");
      o.port = static_cast<int>(p);
    } else if (a == "--listen") {
      o.listen = value();
      if (o.listen.empty()) throw InputError("--listen: needs an address");
    } else if (a == "--max-upload-mb") {
      o.max_upload_mb = ParseInt("--max-upload-mb", value());
      if (o.max_upload_mb < 1 || o.max_upload_mb > 4096) throw InputError("--max-upload-mb: must be in [1, 4096]");
    } else if (a == "--open") {
      o.open = true;
    } else {
      throw InputError("studio: unknown option '" + a + "' (--port N, --open, --listen ADDR, --max-upload-mb M)");
    }
  }
  return o;
}

int StudioMain(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  StudioOptions o;
  try {
    o = ParseStudioOptions(args);
  } catch (const InputError& e) {
    err << "glassgen: " << e.what() << "\n";
    return static_cast<int>(ExitCode::BadInput);
  }
  // SIGINT/SIGTERM are taken by one thread (sigwait) that stops the server:
  // block them before any thread starts, so every thread inherits the mask.
  sigset_t stop;
  sigemptyset(&stop);
  sigaddset(&stop, SIGINT);
  sigaddset(&stop, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop, nullptr);
  std::signal(SIGPIPE, SIG_IGN);
  const std::string root = TempRoot();
  int code = 0;
  {
    Tabs tabs(root);
    httplib::Server server;
    server.set_payload_max_length(static_cast<size_t>(o.max_upload_mb) * 1024 * 1024 + 64 * 1024);
    server.set_read_timeout(10, 0);
    const int port = o.port == 0 ? server.bind_to_any_port(o.listen) : (server.bind_to_port(o.listen, o.port) ? o.port : -1);
    if (port < 0) {
      err << "glassgen: --port: cannot listen on " << o.listen << ":" << o.port << " (in use? try --port 0)\n";
      code = static_cast<int>(ExitCode::BadInput);
    } else {
      AddRoutes(server, tabs, o, port);
      const std::string host = o.listen.find(':') != std::string::npos ? "[" + o.listen + "]" : o.listen;
      const std::string url = "http://" + (o.listen == "0.0.0.0" ? std::string("127.0.0.1") : host) + ":" +
                              std::to_string(port) + "/";
      out << "glassgen studio: " << url << " (Ctrl-C stops it)\n" << std::flush;
      if (o.open) OpenBrowser(url, err);
      std::thread signals([&] {
        int sig = 0;
        sigwait(&stop, &sig);
        server.stop();
      });
      std::mutex m;
      std::condition_variable cv;
      bool done = false;
      std::thread reaper([&] {
        std::unique_lock<std::mutex> lock(m);
        while (!cv.wait_for(lock, std::chrono::seconds(2), [&] { return done; })) tabs.DropIdle();
      });
      server.listen_after_bind();
      {
        std::lock_guard<std::mutex> lock(m);
        done = true;
      }
      cv.notify_all();
      reaper.join();
      pthread_kill(signals.native_handle(), SIGTERM);  // wakes sigwait if the server stopped on its own
      signals.join();
    }
  }
  std::error_code ec;
  std::filesystem::remove_all(root, ec);
  return code;
}

}  // namespace glassgen::studio
