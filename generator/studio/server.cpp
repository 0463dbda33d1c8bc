// The studio's routes (server.h). Every window is made by RunCommand, the
// command line's own entry point, with its files kept in memory.
#include "server.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iterator>
#include <fstream>
#include <set>
#include <sstream>

#include <httplib.h>
#include <nlohmann/json.hpp>

#include "app/cli.h"
#include "assets.h"
#include "color/palette.h"
#include "page_design.h"
#include "photo/image.h"
#include "util/error.h"
#include "util/json_writer.h"
#include "shop_zip.h"

namespace glassgen::studio {
namespace {

using httplib::Request;
using httplib::Response;
using nlohmann::json;

// Windows the studio makes are limited well below the command line's
// budgets: a page is for designing, not for million-cell runs.
const std::vector<std::string> kStudioBudget = {"--max-cells", "60000", "--max-memory", "2048"};

// One line, as the command line prints it, with its status.
void Fail(Response& res, int status, const std::string& line) {
  res.status = status;
  std::string text = line;
  if (text.rfind("glassgen", 0) != 0) text = "glassgen: " + text;
  while (!text.empty() && text.back() == '\n') text.pop_back();
  res.set_content(text + "\n", "text/plain; charset=utf-8");
}

struct Run {
  int code = 0;
  std::string message;  // the command line's error line(s)
  FileBytes files;
  double ms = 0;
};

Run RunWindowArgs(std::vector<std::string> args, const std::string& formats) {
  args.push_back("--formats");
  args.push_back(formats);
  args.push_back("-q");
  args.insert(args.end(), kStudioBudget.begin(), kStudioBudget.end());
  Run r;
  std::ostringstream out, err;
  const auto t0 = std::chrono::steady_clock::now();
  r.code = RunCommand(args, out, err, &r.files);
  r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  r.message = err.str();
  return r;
}

// The command line's exit code as an HTTP status: bad input 400, else 500.
bool Failed(const Run& r, Response& res) {
  if (r.code == 0) return false;
  std::string line = r.message;
  // Warnings come before the error: the last line is the one that stopped it.
  if (size_t nl = line.rfind('\n', line.size() > 1 ? line.size() - 2 : 0); nl != std::string::npos && nl + 1 < line.size())
    line = line.substr(nl + 1);
  Fail(res, r.code == static_cast<int>(ExitCode::BadInput) ? 400 : 500, line.empty() ? "window failed" : line);
  return true;
}

std::shared_ptr<Tab> TabOf(Tabs& tabs, const Request& req, Response& res) {
  auto tab = tabs.Find(req.get_param_value("tab"));
  if (!tab) Fail(res, 404, "studio: unknown tab (reload the page)");
  return tab;
}

// The design with some fields replaced or removed (null).
std::string Edited(const std::string& design, const json& changes) {
  json d = json::parse(design, nullptr, false);
  if (!d.is_object()) return design;  // DesignToArgs names the error
  for (auto it = changes.begin(); it != changes.end(); ++it) {
    if (it->is_null()) d.erase(it.key());
    else d[it.key()] = *it;
  }
  return d.dump();
}

std::vector<std::string> TabArgs(Tab& tab, const std::string& design) {
  std::string photo;
  {
    std::lock_guard<std::mutex> lock(tab.mutex);
    photo = tab.photo_path;
  }
  return DesignToArgs(design, photo);
}

void ServeAsset(httplib::Server& server, const std::string& path, const std::string& name, const std::string& type) {
  server.Get(path, [name, type](const Request&, Response& res) {
    const Asset* a = FindAsset(name);
    res.set_header("Cache-Control", "no-cache");
    res.set_content(AssetText(*a), type);
  });
}

// The photo's kind by its first bytes; "" when none glassgen reads.
std::string PhotoExtension(const std::string& b) {
  auto starts = [&](const char* magic, size_t n) { return b.size() >= n && b.compare(0, n, magic, n) == 0; };
  if (starts("\x89PNG\r\n\x1a\n", 8)) return ".png";
  if (starts("\xff\xd8\xff", 3)) return ".jpg";
  if (starts("GIF8", 4)) return ".gif";
  if (starts("BM", 2)) return ".bmp";
  if (starts("II*\0", 4) || starts("MM\0*", 4)) return ".tif";
  if (starts("RIFF", 4) && b.size() >= 12 && b.compare(8, 4, "WEBP") == 0) return ".webp";
  return "";
}

void PostPhoto(Tabs& tabs, const StudioOptions& o, const Request& req, Response& res) {
  auto tab = TabOf(tabs, req, res);
  if (!tab) return;
  if (req.body.size() > static_cast<size_t>(o.max_upload_mb) * 1024 * 1024)
    return Fail(res, 413, "--max-upload-mb: the photo is over " + std::to_string(o.max_upload_mb) + " MB");
  const std::string ext = PhotoExtension(req.body);
  if (ext.empty()) return Fail(res, 400, "--photo: not a picture (PNG, JPEG, GIF, BMP, TIFF or WebP)");
  const std::string path = tab->dir + "/photo" + ext, temp = tab->dir + "/upload" + ext;
  {
    std::ofstream f(temp, std::ios::binary | std::ios::trunc);
    f.write(req.body.data(), static_cast<std::streamsize>(req.body.size()));
    if (!f) return Fail(res, 500, "studio: cannot store the photo");
  }
  try {
    CheckPhotoFile("--photo", temp);
    (void)ReadPhoto("--photo", temp);  // the whole picture decodes, within the image limits
  } catch (const InputError& e) {
    std::remove(temp.c_str());
    return Fail(res, 400, e.what());
  }
  std::lock_guard<std::mutex> lock(tab->mutex);
  if (!tab->photo_path.empty()) std::remove(tab->photo_path.c_str());
  std::rename(temp.c_str(), path.c_str());
  tab->photo_path = path;
  res.set_content("{\"photo\": true}", "application/json");
}

void PostPattern(Tabs& tabs, const Request& req, Response& res) {
  auto tab = TabOf(tabs, req, res);
  if (!tab) return;
  const unsigned long long mine = ++tab->patterns;
  std::lock_guard<std::mutex> one_at_a_time(tab->pattern_mutex);
  if (mine != tab->patterns.load()) return res.set_content("{\"superseded\": true}", "application/json");
  const Run r = RunWindowArgs(TabArgs(*tab, Edited(req.body, {{"print", nullptr}})), "svg,json,bom");
  if (Failed(r, res)) return;
  std::string name;
  for (const auto& [file, bytes] : r.files)
    if (file.size() > 4 && file.compare(file.size() - 4, 4, ".svg") == 0) name = file.substr(0, file.size() - 4);
  JsonWriter w;
  w.Raw("{").Key("name", false).String(name).Key("ms").Number(r.ms);
  w.Key("svg").String(r.files.at(name + ".svg")).Key("bom").String(r.files.at(name + "_bom.csv"));
  w.Key("warnings").String(r.message).Key("layout").Raw(r.files.at(name + ".json")).Raw("}");
  res.set_content(w.str(), "application/json");
}

void PostZip(Tabs& tabs, const Request& req, Response& res) {
  auto tab = TabOf(tabs, req, res);
  if (!tab) return;
  const std::string paper = req.has_param("paper") ? req.get_param_value("paper") : "a4";
  std::vector<std::string> args = TabArgs(*tab, Edited(req.body, {{"print", nullptr}}));
  args.push_back("--print");
  args.push_back(paper);
  Run r = RunWindowArgs(args, "json,png,inc,svg,dxf,pdf,bom");
  if (Failed(r, res)) return;
  std::string name = "Window";
  for (const auto& [file, bytes] : r.files)
    if (file.size() > 5 && file.compare(file.size() - 5, 5, ".json") == 0) name = file.substr(0, file.size() - 5);
  {
    // The photo goes in under the name NAME.json records, so --design finds it.
    std::lock_guard<std::mutex> lock(tab->mutex);
    if (!tab->photo_path.empty() && std::find(args.begin(), args.end(), tab->photo_path) != args.end()) {
      std::ifstream in(tab->photo_path, std::ios::binary);
      r.files[tab->photo_path.substr(tab->photo_path.rfind('/') + 1)] =
          std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    }
  }
  res.set_header("Content-Disposition", "attachment; filename=\"" + name + ".zip\"");
  res.set_content(ZipFiles(r.files), "application/zip");
}

// The render's files in a fresh folder of the tab's: the window as Pane.inc
// with its maps, the scene and the library includes.
void PostRender(Tabs& tabs, const Request& req, Response& res) {
  auto tab = TabOf(tabs, req, res);
  if (!tab) return;
  std::vector<std::string> args = TabArgs(*tab, Edited(req.body, {{"name", "Pane"}, {"print", nullptr}}));
  args.insert(args.end(), {"--max-screen-px", "640"});
  const Run r = RunWindowArgs(args, "png,inc");
  if (Failed(r, res)) return;
  std::lock_guard<std::mutex> lock(tab->mutex);
  tab->render.reset();
  const std::string dir = tab->dir + "/render" + std::to_string(++tab->renders);
  std::error_code ec;
  std::filesystem::remove_all(tab->dir + "/render" + std::to_string(tab->renders - 1), ec);
  std::filesystem::create_directories(dir);
  FileBytes files = r.files;
  for (const Asset* a : AllAssets()) {
    const std::string name = a->name;
    if (name.size() > 4 && (name.compare(name.size() - 4, 4, ".inc") == 0 || name.compare(name.size() - 4, 4, ".ini") == 0 ||
                            name == "studio.pov"))
      files[name] = AssetText(*a);
  }
  for (const auto& [name, bytes] : files) {
    std::ofstream f(dir + "/" + name, std::ios::binary);
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!f) return Fail(res, 500, "studio: cannot write the render's files");
  }
  tab->render = std::make_unique<RenderJob>(dir);
  res.status = 202;
  res.set_content("{\"state\": \"running\"}", "application/json");
}

void GetRender(Tabs& tabs, const Request& req, Response& res) {
  auto tab = TabOf(tabs, req, res);
  if (!tab) return;
  RenderStatus s;
  {
    std::lock_guard<std::mutex> lock(tab->mutex);
    if (tab->render) s = tab->render->Status();
  }
  JsonWriter w;
  w.Raw("{").Key("state", false).String(s.state).Key("stage").String(s.stage).Key("progress").Number(s.progress);
  w.Key("pictures").Int(s.pictures).Key("message").String(s.message).Raw("}");
  res.set_content(w.str(), "application/json");
}

void GetRenderPicture(Tabs& tabs, const Request& req, Response& res) {
  auto tab = TabOf(tabs, req, res);
  if (!tab) return;
  std::string png;
  {
    std::lock_guard<std::mutex> lock(tab->mutex);
    if (tab->render) png = tab->render->Picture();
  }
  if (png.empty()) return Fail(res, 404, "studio: no picture rendered yet");
  res.set_header("Cache-Control", "no-store");
  res.set_content(png, "image/png");
}

void CancelRender(Tabs& tabs, const Request& req, Response& res) {
  auto tab = TabOf(tabs, req, res);
  if (!tab) return;
  std::lock_guard<std::mutex> lock(tab->mutex);
  if (tab->render) tab->render->Cancel();
  res.set_content("{\"state\": \"cancelled\"}", "application/json");
}

void GetPalette(const Request& req, Response& res) {
  const std::string name = req.get_param_value("name");
  const auto names = PaletteNames();
  if (std::find(names.begin(), names.end(), name) == names.end())
    return Fail(res, 400, "--palette: unknown built-in palette '" + name.substr(0, 40) + "'");
  const Palette p = LoadPalette("--palette", name);
  JsonWriter w;
  w.Raw("{").Key("name", false).String(p.name).Key("glasses").Raw("[");
  for (size_t k = 0; k < p.entries.size(); ++k)
    w.Raw(k ? ", {" : "{").Key("code", false).String(p.entries[k].code).Key("color").String(HexColor(p.entries[k].srgb))
        .Key("name").String(p.entries[k].name).Raw("}");
  w.Raw("]}");
  res.set_content(w.str(), "application/json");
}

void PostTab(Tabs& tabs, const StudioOptions& o, const Request&, Response& res) {
  JsonWriter w;
  w.Raw("{").Key("tab", false).String(tabs.Open()).Key("max_upload_mb").Int(o.max_upload_mb).Key("palettes").Raw("[");
  const auto names = PaletteNames();
  for (size_t k = 0; k < names.size(); ++k) (k ? w.Raw(", ") : w).String(names[k]);
  w.Raw("]}");
  res.set_content(w.str(), "application/json");
}

// Wraps a route: whatever it throws becomes one line and a status, and the
// server goes on.
template <typename F>
httplib::Server::Handler Guarded(F f) {
  return [f](const Request& req, Response& res) {
    try {
      f(req, res);
    } catch (const DesignError& e) {
      Fail(res, 400, e.what());
    } catch (const InputError& e) {
      Fail(res, 400, e.what());
    } catch (const std::bad_alloc&) {
      Fail(res, 503, "studio: out of memory");
    } catch (const std::exception& e) {
      Fail(res, 500, std::string("studio: internal error: ") + e.what());
    }
  };
}

// Host and Origin must name this server: a page of another site that
// rebinds its name to 127.0.0.1 still sends its own name.
bool OwnRequest(const std::set<std::string>& hosts, const Request& req, Response& res) {
  const std::string host = req.get_header_value("Host");
  if (!hosts.count(host)) {
    Fail(res, 403, "studio: Host '" + host.substr(0, 80) + "' is not this server (requests from other sites are refused)");
    return false;
  }
  if (req.has_header("Origin")) {
    const std::string origin = req.get_header_value("Origin");
    if (origin.rfind("http://", 0) != 0 || !hosts.count(origin.substr(7))) {
      Fail(res, 403, "studio: Origin '" + origin.substr(0, 80) + "' is not this server");
      return false;
    }
  }
  return true;
}

std::set<std::string> OwnHosts(const StudioOptions& o, int port) {
  const std::string p = ":" + std::to_string(port);
  std::set<std::string> hosts = {"127.0.0.1" + p, "localhost" + p, "[::1]" + p};
  if (o.listen != "127.0.0.1" && o.listen != "0.0.0.0") hosts.insert(o.listen + p);
  return hosts;
}

}  // namespace

void AddRoutes(httplib::Server& server, Tabs& tabs, const StudioOptions& o, int port) {
  const std::set<std::string> hosts = OwnHosts(o, port);
  server.set_pre_routing_handler([hosts](const Request& req, Response& res) {
    return OwnRequest(hosts, req, res) ? httplib::Server::HandlerResponse::Unhandled
                                       : httplib::Server::HandlerResponse::Handled;
  });
  server.set_error_handler([&o](const Request& req, Response& res) {
    if (!res.body.empty()) return;
    if (res.status == 413) Fail(res, 413, "--max-upload-mb: the request is over " + std::to_string(o.max_upload_mb) + " MB");
    else Fail(res, res.status, "studio: HTTP " + std::to_string(res.status) + " for " + req.path.substr(0, 80));
  });
  ServeAsset(server, "/", "studio.html", "text/html; charset=utf-8");
  ServeAsset(server, "/studio.js", "studio.js", "text/javascript; charset=utf-8");
  ServeAsset(server, "/studio.css", "studio.css", "text/css; charset=utf-8");
  server.Post("/api/tab", Guarded([&](const Request& q, Response& r) { PostTab(tabs, o, q, r); }));
  server.Post("/api/close", Guarded([&](const Request& q, Response& r) {
    tabs.Close(q.get_param_value("tab"));
    r.set_content("{}", "application/json");
  }));
  server.Post("/api/ping", Guarded([&](const Request& q, Response& r) {
    if (TabOf(tabs, q, r)) r.set_content("{}", "application/json");
  }));
  server.Get("/api/palette", Guarded(GetPalette));
  server.Post("/api/photo", Guarded([&](const Request& q, Response& r) { PostPhoto(tabs, o, q, r); }));
  server.Post("/api/pattern", Guarded([&](const Request& q, Response& r) { PostPattern(tabs, q, r); }));
  server.Post("/api/zip", Guarded([&](const Request& q, Response& r) { PostZip(tabs, q, r); }));
  server.Post("/api/render", Guarded([&](const Request& q, Response& r) { PostRender(tabs, q, r); }));
  server.Get("/api/render", Guarded([&](const Request& q, Response& r) { GetRender(tabs, q, r); }));
  server.Get("/api/render.png", Guarded([&](const Request& q, Response& r) { GetRenderPicture(tabs, q, r); }));
  server.Post("/api/render/cancel", Guarded([&](const Request& q, Response& r) { CancelRender(tabs, q, r); }));
  server.Post("/api/open", Guarded([](const Request& q, Response& r) {
    r.set_content(DesignFromLayoutJson(q.body), "application/json");
  }));
}

}  // namespace glassgen::studio
