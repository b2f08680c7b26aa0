// Chapter 10: one JSON value of a scene file and where it is ("objects[2].material"), so that
// every error names the file and the field. Chapter 11 reads its particle emitters with it.
#pragma once

#include "app.hpp"
#include "error.hpp"
#include "untrusted.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <set>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace vkt {

using Json = nlohmann::json;

//> json-fields
// One JSON value and where it is in the file ("objects[2].material"), so that every error names
// the field. Reading a key marks it used; keys never read are warned about by checkKeys().
class Field {
  public:
    Field(const std::string& file, const Json& value, std::string path)
        : file_(file), v_(value), path_(std::move(path)) {}

    [[noreturn]] void fail(const std::string& what) const { throw Error(where() + ": " + what); }
    // "scene FILE: objects[2].material": how a message names this value.
    std::string where() const {
        return "scene " + printable(file_, 300) + (path_.empty() ? "" : ": " + printable(path_, 200));
    }
    const std::string& path() const { return path_; }
    const Json& json() const { return v_; }
    bool has(const char* key) {
        used_.insert(key);
        return v_.is_object() && v_.contains(key);
    }
    Field at(const char* key) {
        used_.insert(key);
        return Field(file_, v_.at(key), join(key));
    }
    Field item(size_t i) const { return Field(file_, v_.at(i), path_ + "[" + std::to_string(i) + "]"); }
    size_t size() const { return v_.size(); }

    void expect(Json::value_t type, const char* what) const {
        const bool ok = type == Json::value_t::number_float ? v_.is_number() : v_.type() == type;
        if (!ok) fail(std::string("expected ") + what + ", got " + describe());
    }
    double number(double lo, double hi) const {
        expect(Json::value_t::number_float, "a number");
        const double d = v_.get<double>();
        if (!std::isfinite(d)) fail("the number is not finite");
        if (d < lo || d > hi)
            fail("must be in [" + shortestDecimal(lo) + ", " + shortestDecimal(hi) + "], got " + shortestDecimal(d));
        return d;
    }
    glm::vec3 vec3(double lo, double hi) const {
        if (!v_.is_array() || v_.size() != 3) fail("expected an array of 3 numbers, got " + describe());
        return {float(item(0).number(lo, hi)), float(item(1).number(lo, hi)), float(item(2).number(lo, hi))};
    }
    std::string string() const {
        expect(Json::value_t::string, "a string");
        const std::string& s = v_.get_ref<const std::string&>();
        // A name with a NUL in it would end early when it reaches the file system: another file.
        if (s.find('\0') != std::string::npos) fail("the string " + quote(s, 60) + " contains a NUL character");
        return s;
    }
    bool boolean() const {
        expect(Json::value_t::boolean, "true or false");
        return v_.get<bool>();
    }
    // Optional members with defaults.
    double number(const char* key, double fallback, double lo, double hi) {
        return has(key) ? at(key).number(lo, hi) : fallback;
    }
    glm::vec3 vec3(const char* key, glm::vec3 fallback, double lo, double hi) {
        return has(key) ? at(key).vec3(lo, hi) : fallback;
    }
    std::string string(const char* key, const std::string& fallback) { return has(key) ? at(key).string() : fallback; }
    double number(const char* key, double fallback, ValueRange r) { return number(key, fallback, r.lo, r.hi); }
    glm::vec3 vec3(const char* key, glm::vec3 fallback, ValueRange r) { return vec3(key, fallback, r.lo, r.hi); }

    void checkKeys() const {
        if (!v_.is_object()) return;
        for (const auto& [key, value] : v_.items())
            if (!used_.count(key)) // warn() looks for a stop: a file may hold millions of unknown keys
                warn("scene " + printable(file_, 300) + ": " + (path_.empty() ? "(top level)" : printable(path_, 200)) +
                     ": unknown key " + quote(key, 60) + " ignored");
    }

  private:
    std::string join(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
    // The value that was found, briefly: a container by its size (dumping it whole could print
    // megabytes), a string quoted with its control characters escaped.
    std::string describe() const {
        if (v_.is_array()) return "an array of " + std::to_string(v_.size()) + " element(s)";
        if (v_.is_object()) return "an object of " + std::to_string(v_.size()) + " key(s)";
        if (v_.is_string()) return "the string " + quote(v_.get_ref<const std::string&>(), 40);
        if (v_.is_null() || v_.is_boolean()) return v_.dump(); // "null", "true": not "null null"
        return std::string(v_.type_name()) + " " + v_.dump();
    }
    const std::string& file_;
    const Json& v_;
    std::string path_;
    std::set<std::string, std::less<>> used_;
};
//< json-fields

// JSON text parsed into a value, or vkt::Error "<what> <file>: <field>: <reason> (line L, column C)".
// Nesting deeper than kMaxJsonDepth is refused before parsing; while parsing, the path to the
// value being read is kept, so that even an error inside the text (a number too large for a
// double) names its field.
Json parseJson(const std::string& what, const std::string& file, std::span<const uint8_t> bytes);

} // namespace vkt
