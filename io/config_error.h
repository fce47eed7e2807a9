// The one error type for bad user input. Its message names the file, the key path,
// the value and the rule; the command line turns it into exit status 2.
#pragma once

#include <stdexcept>
#include <string>

namespace fiberdem {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, std::string key, std::string value, std::string rule)
      : std::runtime_error(compose(file, key, value, rule)),
        file_(std::move(file)), key_(std::move(key)), value_(std::move(value)), rule_(std::move(rule)) {}

  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  const std::string& value() const { return value_; }
  const std::string& rule() const { return rule_; }

 private:
  static std::string compose(const std::string& file, const std::string& key,
                             const std::string& value, const std::string& rule) {
    std::string m = (file.empty() ? std::string("<config>") : file) + ": ";
    if (!key.empty()) m += "key '" + key + "'";
    if (!value.empty()) m += (key.empty() ? "value " : " = ") + value;
    if (!key.empty() || !value.empty()) m += ": ";
    return m + rule;
  }
  std::string file_, key_, value_, rule_;
};

}  // namespace fiberdem
