#pragma once
/// Private to the .cc files that parse JSON description files (scenes, robot
/// descriptions): typed access to the fields of a JSON object, each named by
/// its dotted path ("items.object.region.x", "chains[1].joints[3]"), so that an
/// error names the field and the problem. Includes nlohmann/json: keep it out
/// of public headers.
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "autograsp/common/status.h"

namespace autograsp::internal {

/// Thrown inside a parser only; the parser's entry point turns it into a Status
/// with ParseJsonFile's message layout.
struct FieldError {
  std::string field;
  std::string problem;
};

/// Typed fields of one JSON object; every accessor throws FieldError.
class JsonFields {
 public:
  using json = nlohmann::json;

  JsonFields(const json& j, std::string path) : j_(j), path_(std::move(path)) {
    if (!j_.is_object()) throw FieldError{Name(""), "expected an object, got " + std::string(j_.type_name())};
  }

  /// The dotted path of this object ("" at the top level).
  const std::string& path() const { return path_; }
  /// The dotted path of one of its fields.
  std::string Name(const std::string& key) const {
    if (key.empty()) return path_.empty() ? "(top level)" : path_;
    return path_.empty() ? key : path_ + "." + key;
  }
  bool Has(const std::string& key) const { return j_.contains(key); }
  /// Throws unless every key of the object is in `known` (catches typos).
  void CheckKnownKeys(const std::vector<std::string>& known) const {
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      bool ok = false;
      for (const std::string& k : known) ok = ok || k == it.key();
      if (!ok && it.key().rfind("_comment", 0) != 0) {
        std::string list;
        for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
        throw FieldError{Name(it.key()), "unknown field (known: " + list + ")"};
      }
    }
  }

  JsonFields Child(const std::string& key) const { return JsonFields(Get(key), Name(key)); }

  /// The elements of an array of objects, each named "key[i]".
  std::vector<JsonFields> Objects(const std::string& key) const {
    const json& v = Get(key);
    if (!v.is_array()) throw FieldError{Name(key), "expected an array, got " + std::string(v.type_name())};
    std::vector<JsonFields> out;
    for (size_t i = 0; i < v.size(); ++i) {
      out.emplace_back(v[i], Name(key) + "[" + std::to_string(i) + "]");
    }
    return out;
  }

  std::string String(const std::string& key) const {
    const json& v = Get(key);
    if (!v.is_string()) throw FieldError{Name(key), "expected a string, got " + std::string(v.type_name())};
    std::string s = v.get<std::string>();
    if (s.empty()) throw FieldError{Name(key), "expected a non-empty string"};
    return s;
  }
  std::string String(const std::string& key, const std::string& fallback) const {
    return Has(key) ? String(key) : fallback;
  }

  double Number(const std::string& key) const {
    const json& v = Get(key);
    if (!v.is_number()) throw FieldError{Name(key), "expected a number, got " + std::string(v.type_name())};
    const double x = v.get<double>();
    if (!std::isfinite(x)) throw FieldError{Name(key), "expected a finite number"};
    return x;
  }
  double Number(const std::string& key, double fallback) const {
    return Has(key) ? Number(key) : fallback;
  }

  double NonNegative(const std::string& key) const {
    const double x = Number(key);
    if (x < 0) throw FieldError{Name(key), "expected >= 0, got " + std::to_string(x)};
    return x;
  }
  double Positive(const std::string& key) const {
    const double x = Number(key);
    if (!(x > 0)) throw FieldError{Name(key), "expected > 0, got " + std::to_string(x)};
    return x;
  }

  bool Boolean(const std::string& key) const {
    const json& v = Get(key);
    if (!v.is_boolean()) throw FieldError{Name(key), "expected true or false, got " + Short(v)};
    return v.get<bool>();
  }

  int PositiveInt(const std::string& key) const {
    const json& v = Get(key);
    if (!v.is_number_integer() || v.get<long long>() <= 0 || v.get<long long>() > (1 << 30)) {
      throw FieldError{Name(key), "expected a positive integer, got " + v.dump()};
    }
    return v.get<int>();
  }

  /// An array of finite numbers; `n` > 0 requires exactly n of them.
  std::vector<double> Numbers(const std::string& key, size_t n = 0) const {
    const json& v = Get(key);
    if (!v.is_array() || (n != 0 && v.size() != n)) {
      throw FieldError{Name(key), "expected an array of " +
                                      (n ? std::to_string(n) : std::string("any number of")) +
                                      " numbers, got " + Short(v)};
    }
    std::vector<double> out;
    for (const json& e : v) {
      if (!e.is_number() || !std::isfinite(e.get<double>())) {
        throw FieldError{Name(key), "expected finite numbers, got " + Short(v)};
      }
      out.push_back(e.get<double>());
    }
    return out;
  }

  /// A non-empty array of non-empty strings; `n` > 0 requires exactly n.
  std::vector<std::string> Strings(const std::string& key, size_t n = 0) const {
    const json& v = Get(key);
    if (!v.is_array() || v.empty() || (n != 0 && v.size() != n)) {
      throw FieldError{Name(key), "expected an array of " +
                                      (n ? std::to_string(n) : std::string("1 or more")) +
                                      " strings, got " + Short(v)};
    }
    std::vector<std::string> out;
    for (const json& e : v) {
      if (!e.is_string() || e.get<std::string>().empty()) {
        throw FieldError{Name(key), "expected non-empty strings, got " + Short(v)};
      }
      out.push_back(e.get<std::string>());
    }
    return out;
  }

  /// A [lo, hi] pair with lo <= hi.
  std::pair<double, double> Interval(const std::string& key) const {
    const std::vector<double> v = Numbers(key, 2);
    if (v[0] > v[1]) throw FieldError{Name(key), "expected [lo, hi] with lo <= hi"};
    return {v[0], v[1]};
  }

 private:
  const json& Get(const std::string& key) const {
    auto it = j_.find(key);
    if (it == j_.end()) throw FieldError{Name(key), "missing"};
    return *it;
  }
  /// A value for a message, cut to a readable length.
  static std::string Short(const json& v) {
    std::string s = v.dump();
    return s.size() > 120 ? s.substr(0, 117) + "..." : s;
  }

  const json& j_;
  std::string path_;
};

/// Reads and parses a JSON file, then runs `parse(root)`; a missing file is
/// kNotFound, bad JSON or a FieldError kInvalidInput, each message starting with
/// "<what> <path>: " and naming the field.
template <typename T, typename Parse>
Result<T> ParseJsonFile(const std::string& what, const std::string& path, Parse&& parse) {
  std::ifstream in(path);
  if (!in) return NotFound(what + " " + path + ": cannot be opened");
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    return InvalidInput(what + " " + path + ": not valid JSON: " + e.what());
  }
  try {
    return parse(root);
  } catch (const FieldError& e) {
    return InvalidInput(what + " " + path + ": field '" + e.field + "': " + e.problem);
  } catch (const nlohmann::json::exception& e) {
    return InvalidInput(what + " " + path + ": " + e.what());
  }
}

}  // namespace autograsp::internal
