// The machine-readable report: a Result as JSON, schema "shadecheck.compare" version 1.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "compare/result.h"

namespace shadecheck::report {

// The schema's name and version, written as "schema" and "version" at the top level.
// The version goes up whenever a key is removed or changes meaning; adding keys does
// not change it. report/json_schema.md documents every key.
inline constexpr std::string_view jsonSchemaName = "shadecheck.compare";
inline constexpr int jsonSchemaVersion = 1;

// The whole Result, every region included. Numbers that JSON cannot hold (psnr = +inf,
// hardfail = +inf) are the strings "inf" / "-inf" / "nan"; figures that could not be
// computed (an empty class) are null; absent parts (no classes, no detectors) are null.
// cli/ may add keys of its own (gates, timings) to the returned object.
nlohmann::json toJson(const compare::Result& result);

// A number as this schema writes it: the value, or "inf" / "-inf" / "nan" (JSON has
// none of those), so that other reports built on it follow the same convention.
nlohmann::json jsonNumber(double value);

// The text of a JSON document, always valid UTF-8: a byte that is not part of
// well-formed UTF-8 (a Latin-1 file name, a scene's stray byte quoted in its error)
// becomes U+FFFD rather than nlohmann's exception. indent < 0: one line; else pretty,
// ending in a newline.
std::string jsonText(const nlohmann::json& document, int indent = 2);

// Writes toJson(result), indented, atomically (a temporary file renamed into place).
// Throws image::ImageError naming path when it cannot be written.
void writeJson(const compare::Result& result, const std::filesystem::path& path);

}  // namespace shadecheck::report
