#pragma once
// The one error type for bad input: names the file, the line (0 if unknown), the key
// (may be empty) and what was expected. Every reader throws it; the CLI prints what()
// and exits with status 2.
#include <stdexcept>
#include <string>

namespace tumble {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, std::string key, const std::string& message)
      : std::runtime_error(compose(file, line, key, message)),
        file_(std::move(file)), line_(line), key_(std::move(key)) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

 private:
  static std::string compose(const std::string& file, int line, const std::string& key,
                             const std::string& message) {
    std::string s = file;
    if (line > 0) s += ":" + std::to_string(line);
    s += ": ";
    if (!key.empty()) s += "key '" + key + "': ";
    return s + message;
  }
  std::string file_;
  int line_;
  std::string key_;
};

}  // namespace tumble
