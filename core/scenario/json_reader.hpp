// Strict reading of JSON objects: every key must be present with the right type, no key may be
// unknown, numbers must be finite. Each failure is an InputError naming the file and the key path.
#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

namespace aeos {

using Json = nlohmann::ordered_json;

/// Parses text as JSON; a syntax error becomes "<file>: not valid JSON: <where and why>".
Json parse_json_text(const std::string& text, const std::string& file);

class JsonObjectReader {
 public:
  /// path is the key path of this object ("" at the top level).
  JsonObjectReader(const Json& object, std::string file, std::string path);
  /// The reader keeps a reference: a temporary would dangle.
  JsonObjectReader(Json&& object, std::string file, std::string path) = delete;

  double number(const char* key);
  int64_t integer(const char* key, int64_t lo, int64_t hi);
  uint64_t unsigned_integer(const char* key);
  std::string string(const char* key);
  const Json& array(const char* key);
  JsonObjectReader object(const char* key);
  const Json& any(const char* key);

  /// Fails on the first key that no accessor asked for.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  std::string key_path(const std::string& key) const;
  const std::string& file() const { return file_; }

 private:
  const Json& get(const char* key);

  const Json& object_;
  std::string file_, path_;
  std::set<std::string> seen_;
};

/// Name of a JSON value's type as a user would say it.
std::string json_type_name(const Json& j);

}  // namespace aeos
