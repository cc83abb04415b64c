// The machine-readable report: a Result as JSON, schema "shadecheck.compare" version 1.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "compare/read_pair.h"
#include "compare/result.h"
#include "image/provenance.h"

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

// A provenance record as a JSON object of strings, one key per entry (README,
// "Provenance"; JSON objects have no order, so the record's is not kept).
nlohmann::json provenanceJson(const image::Provenance& record);

// What `compare` records of itself and its inputs beside the figures.
struct CompareRecord {
    image::Provenance provenance;  // the build and machine that measured
    compare::InputRecord reference;
    compare::InputRecord test;
};

// toJson(result) with "provenance" and "inputs" (report/json_schema.md) added.
nlohmann::json toJson(const compare::Result& result, const CompareRecord& record);

// Writes toJson(result), or with record toJson(result, *record), indented, atomically
// (a temporary file renamed into place). Throws image::ImageError naming path when it
// cannot be written.
void writeJson(const compare::Result& result, const std::filesystem::path& path,
               const CompareRecord* record = nullptr);

}  // namespace shadecheck::report
