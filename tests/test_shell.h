// Shell commands from tests: exit code and combined stdout + stderr, file
// contents, and a fresh scratch folder per test binary.
#pragma once
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

struct ShellResult {
  int code;
  std::string out;
};

inline ShellResult Shell(const std::string& cmd) {
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  std::string s;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) s.append(buf, n);
  int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, s};
}

inline std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// An empty folder named after `tag` and this process under gtest's TempDir.
inline std::string ScratchDir(const std::string& tag) {
  std::string d = ::testing::TempDir() + tag + "_" + std::to_string(getpid());
  Shell("rm -rf '" + d + "' && mkdir -p '" + d + "'");
  return d;
}
