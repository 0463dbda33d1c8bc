#include "support/process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "support/files.h"

namespace glassgen_test {

Child Spawn(const std::vector<std::string>& argv, const RunOptions& o) {
  Child c;
  c.capture = ScratchDir("capture");
  c.merge_stderr = o.merge_stderr;
  const std::string out = c.capture + "/stdout", err = c.capture + "/stderr";
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  // The environment, built before fork (the child may only exec).
  std::vector<std::string> env_strings;
  for (char** e = environ; *e; ++e) {
    std::string kv = *e, name = kv.substr(0, kv.find('='));
    bool replaced = false;
    for (const auto& o_kv : o.env) replaced |= o_kv.substr(0, o_kv.find('=')) == name;
    if (!replaced) env_strings.push_back(kv);
  }
  env_strings.insert(env_strings.end(), o.env.begin(), o.env.end());
  std::vector<char*> envp;
  for (auto& kv : env_strings) envp.push_back(kv.data());
  envp.push_back(nullptr);
  c.pid = fork();
  if (c.pid != 0) return c;
  // The child: only async-signal-safe calls from here on.
  if (!o.cwd.empty() && chdir(o.cwd.c_str()) != 0) _exit(127);
  int fo = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  int fe = o.merge_stderr ? fo : open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  int fi = open("/dev/null", O_RDONLY);
  if (fo < 0 || fe < 0 || fi < 0) _exit(127);
  dup2(fi, 0), dup2(fo, 1), dup2(fe, 2);
  setpgid(0, 0);  // its own group: a timeout kills what it started too
  execvpe(args[0], args.data(), envp.data());
  _exit(127);
}

RunResult Wait(Child& c, double timeout_s) {
  RunResult r;
  auto t0 = std::chrono::steady_clock::now();
  int status = 0;
  for (;;) {
    pid_t w = waitpid(c.pid, &status, WNOHANG);
    if (w == c.pid || w < 0) break;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > timeout_s) {
      kill(-c.pid, SIGKILL);
      kill(c.pid, SIGKILL);
      waitpid(c.pid, &status, 0);
      r.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  if (WIFEXITED(status)) r.code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status), r.code = 128 + r.signal;
  r.out = Slurp(c.capture + "/stdout");
  if (!c.merge_stderr) r.err = Slurp(c.capture + "/stderr");
  RemoveTree(c.capture);
  c.pid = -1;
  return r;
}

RunResult Run(const std::vector<std::string>& argv, const RunOptions& o) {
  Child c = Spawn(argv, o);
  return Wait(c, o.timeout_s);
}

std::vector<std::string> GlassgenArgv(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {GLASSGEN_BIN};
  argv.insert(argv.end(), args.begin(), args.end());
  return argv;
}

RunResult Glassgen(const std::vector<std::string>& args, const RunOptions& o) { return Run(GlassgenArgv(args), o); }

RunResult Shell(const std::string& script, RunOptions o) {
  o.merge_stderr = true;
  return Run({"/bin/bash", "-c", script}, o);
}

std::vector<RunResult> ShellAll(const std::vector<std::string>& scripts, RunOptions o) {
  o.merge_stderr = true;
  std::vector<Child> children;
  for (const std::string& s : scripts) children.push_back(Spawn({"/bin/bash", "-c", s}, o));
  std::vector<RunResult> results;
  for (Child& c : children) results.push_back(Wait(c, o.timeout_s));
  return results;
}

std::vector<std::string> Words(const std::string& s) {
  std::vector<std::string> w;
  std::string cur;
  for (char c : s) {
    if (c == ' ') {
      if (!cur.empty()) w.push_back(cur), cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) w.push_back(cur);
  return w;
}

std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string Join(const std::vector<std::string>& args) {
  std::string s = "glassgen";
  for (const auto& a : args) s += " " + Quote(a);
  return s;
}

std::vector<std::string> GlassgenFormats() {
  // "glassgen: --formats: unknown format 'x' (bom, dxf, ..., svg)".
  const std::string err = Glassgen({"window", "--formats", "no-such-format", "--out", "/nonexistent/x"}).err;
  std::vector<std::string> formats;
  const size_t open = err.rfind('('), close = err.rfind(')');
  if (open == std::string::npos || close == std::string::npos || close < open) return formats;
  for (const std::string& f : Words(err.substr(open + 1, close - open - 1))) {
    const std::string name = f.back() == ',' ? f.substr(0, f.size() - 1) : f;
    if (!name.empty() && name != "none") formats.push_back(name);
  }
  return formats;
}

}  // namespace glassgen_test
