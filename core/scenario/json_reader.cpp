#include "core/scenario/json_reader.hpp"

#include <cmath>
#include <string_view>

#include "core/io/errors.hpp"

namespace aeos {

Json parse_json_text(const std::string& text, const std::string& file) {
  try {
    return Json::parse(text);
  } catch (const Json::exception& e) {  // parse_error, or out_of_range for 1e999
    std::string what = e.what();
    // Drop nlohmann's "[json.exception.parse_error.101] " tag: the user needs the where and why.
    if (const auto p = what.find("] "); what.rfind("[json.exception", 0) == 0 && p != std::string::npos)
      what = what.substr(p + 2);
    throw InputError(file + ": not valid JSON: " + what);
  }
}

std::string json_type_name(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned: return "an integer";
    case Json::value_t::number_float: return "a number";
    case Json::value_t::string: return "a string";
    case Json::value_t::array: return "an array";
    case Json::value_t::object: return "an object";
    default: return "an unsupported value";
  }
}

JsonObjectReader::JsonObjectReader(const Json& object, std::string file, std::string path)
    : object_(object), file_(std::move(file)), path_(std::move(path)) {
  if (!object_.is_object()) {
    const std::string where = path_.empty() ? "the top level" : "key '" + path_ + "'";
    throw InputError(file_ + ": " + where + ": expected an object, got " + json_type_name(object_));
  }
}

std::string JsonObjectReader::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void JsonObjectReader::fail(const std::string& key, const std::string& problem) const {
  throw InputError(file_ + ": key '" + key_path(key) + "': " + problem);
}

const Json& JsonObjectReader::get(const char* key) {
  const auto it = object_.find(key);
  if (it == object_.end()) fail(key, "missing");
  seen_.insert(key);
  return *it;
}

const Json& JsonObjectReader::any(const char* key) { return get(key); }

double JsonObjectReader::number(const char* key) {
  const Json& j = get(key);
  if (!j.is_number()) fail(key, "expected a number, got " + json_type_name(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(key, "not a finite number");
  return v;
}

int64_t JsonObjectReader::integer(const char* key, int64_t lo, int64_t hi) {
  const Json& j = get(key);
  if (!j.is_number_integer()) fail(key, "expected an integer, got " + json_type_name(j));
  if (j.is_number_unsigned() && j.get<uint64_t>() > static_cast<uint64_t>(INT64_MAX))
    fail(key, "integer too large");
  const int64_t v = j.get<int64_t>();
  if (v < lo || v > hi)
    fail(key, std::to_string(v) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

uint64_t JsonObjectReader::unsigned_integer(const char* key) {
  const Json& j = get(key);
  if (!j.is_number_integer() || (!j.is_number_unsigned() && j.get<int64_t>() < 0))
    fail(key, "expected a non-negative integer, got " + json_type_name(j));
  return j.get<uint64_t>();
}

std::string JsonObjectReader::string(const char* key) {
  const Json& j = get(key);
  if (!j.is_string()) fail(key, "expected a string, got " + json_type_name(j));
  return j.get<std::string>();
}

const Json& JsonObjectReader::array(const char* key) {
  const Json& j = get(key);
  if (!j.is_array()) fail(key, "expected an array, got " + json_type_name(j));
  return j;
}

JsonObjectReader JsonObjectReader::object(const char* key) { return {get(key), file_, key_path(key)}; }

void JsonObjectReader::finish() const {
  for (const auto& [key, value] : object_.items()) {
    if (!seen_.count(key)) fail(key, "unknown key");
  }
}

}  // namespace aeos
