#pragma once
// Errors with context. InputError is a problem with what the user gave us (exit code 2):
// it names the file and the key path (`ships[2].velocity`) so the message is one useful line.
#include <stdexcept>
#include <string>

namespace usvplan {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InputError : public Error {
 public:
  InputError(std::string file, std::string key, std::string what)
      : Error(compose(file, key, what)), file_(std::move(file)), key_(std::move(key)), what_(std::move(what)) {}
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  const std::string& problem() const { return what_; }

 private:
  static std::string compose(const std::string& file, const std::string& key, const std::string& what) {
    std::string s = file.empty() ? std::string{} : file + ": ";
    if (!key.empty()) s += key + ": ";
    return s + what;
  }
  std::string file_, key_, what_;
};

/// No feasible plan, goal not reached (exit code 1).
class InfeasibleError : public Error {
 public:
  using Error::Error;
};

}  // namespace usvplan
