// JSON serialization of a Result (schema in report/json_schema.md).
#include "report/json_report.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "image/atomic_file.h"

namespace shadecheck::report {

namespace {

using nlohmann::json;

json number(double value) { return jsonNumber(value); }

json number(const std::optional<double>& value) { return value ? number(*value) : json(nullptr); }

json floats(const std::vector<float>& values) {
    json list = json::array();
    for (float v : values) list.push_back(number(v));
    return list;
}

json stats(const compare::ErrorStats& s) {
    json j;
    j["pixels"] = s.size();
    j["measured_pixels"] = s.pixels;
    j["non_finite_pixels"] = s.nonFinitePixels;
    j["mean"] = number(s.mean);
    j["rms"] = number(s.rms);
    j["psnr"] = number(s.psnr);
    j["psnr_peak"] = number(s.peak);
    j["p99"] = number(s.p99);
    j["max"] = nullptr;
    if (s.max) {
        j["max"] = {{"error", number(s.max->error)}, {"x", s.max->x}, {"y", s.max->y},
                    {"channel", s.max->channel}, {"reference", floats(s.max->reference)},
                    {"test", floats(s.max->test)}};
    }
    j["warn_pixels"] = s.warnPixels;
    j["fail_pixels"] = s.failPixels;
    j["warn_percent"] = number(s.warnPercent);
    j["fail_percent"] = number(s.failPercent);
    j["first_non_finite"] = nullptr;
    if (s.firstNonFinite) {
        const compare::NonFiniteValue& v = *s.firstNonFinite;
        j["first_non_finite"] = {{"x", v.x}, {"y", v.y}, {"channel", v.channel},
                                 {"frame", v.inReference ? "reference" : "test"},
                                 {"value", number(v.value)}};
    }
    return j;
}

json detector(const compare::DetectorResult& d) {
    json regions = json::array();
    for (const compare::Region& r : d.regions) {
        json primitives = json::array();
        for (const compare::PrimitiveId& id : r.primitives) primitives.push_back({id.object, id.primitive});
        regions.push_back({{"box", {{"min_x", r.minX}, {"min_y", r.minY}, {"max_x", r.maxX},
                                    {"max_y", r.maxY}}},
                           {"pixels", r.pixels},
                           {"peak_reference_specular", number(r.peakReferenceSpecular)},
                           {"peak_test_specular", number(r.peakTestSpecular)},
                           {"energy_lost", number(r.energyLost)},
                           {"energy_added", number(r.energyAdded)},
                           {"primitives", primitives}});
    }
    return {{"count", d.count()},
            {"pixels", d.pixels},
            {"energy_lost", number(d.energyLost)},
            {"energy_added", number(d.energyAdded)},
            {"ignored_regions", d.ignoredRegions},
            {"ignored_pixels", d.ignoredPixels},
            {"regions", regions}};
}

json thresholds(const compare::Thresholds& t) {
    return {{"fail", number(t.fail)},          {"fail_relative", number(t.failRelative)},
            {"fail_percent", number(t.failPercent)}, {"hard_fail", number(t.hardFail)},
            {"allow_failures", t.allowFailures}, {"warn", number(t.warn)},
            {"warn_relative", number(t.warnRelative)}, {"warn_percent", number(t.warnPercent)},
            {"hard_warn", number(t.hardWarn)}};
}

json detectorOptions(const compare::DetectorOptions& o) {
    return {{"highlight_threshold", number(o.highlightThreshold)},
            {"highlight_ratio", number(o.highlightRatio)},
            {"facet_step", number(o.facetStep)},
            {"pool_threshold", number(o.poolThreshold)},
            {"effect_threshold", number(o.effectThreshold)},
            {"min_region_pixels", o.minRegionPixels}};
}

}  // namespace

// JSON has no infinity or NaN: those become strings, so no figure is ever a silent 0.
json jsonNumber(double value) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    return value;
}

json toJson(const compare::Result& r) {
    json j;
    j["schema"] = jsonSchemaName;
    j["version"] = jsonSchemaVersion;
    j["width"] = r.width;
    j["height"] = r.height;
    j["channels"] = {{"compared", r.channels},
                     {"only_in_reference", r.onlyInReference},
                     {"only_in_test", r.onlyInTest}};
    j["thresholds"] = thresholds(r.thresholds);
    j["detector_options"] = detectorOptions(r.detectorOptions);
    j["overall"] = stats(r.overall);
    j["classes"] = nullptr;
    if (r.classes) {
        json terms = json::object();
        for (const auto& [name, s] : r.classes->interiorTerms) terms[name] = stats(s);
        j["classes"] = {{"interior", stats(r.classes->interior)},
                        {"edge", stats(r.classes->edge)},
                        {"seam", stats(r.classes->seam)},
                        {"interior_excess", r.classes->interiorExcess ? jsonNumber(*r.classes->interiorExcess) : json(nullptr)},
                        {"seam_excess", r.classes->seamExcess ? jsonNumber(*r.classes->seamExcess) : json(nullptr)},
                        {"specular_relative_error", jsonNumber(r.classes->specularRelativeError)},
                        {"coverage", stats(r.classes->coverage)},
                        {"background", stats(r.classes->background)},
                        {"interior_terms", terms}};
    }
    j["detectors"] = nullptr;
    if (r.artifacts || r.effectChanges) {
        j["detectors"] = json::object();
        for (const auto& [name, found] : compare::regionKinds(r)) j["detectors"][std::string(name)] = detector(*found);
    }
    j["verdict"] = toString(r.verdict);
    json reasons = json::array();
    for (const compare::Reason& reason : r.reasons) {
        reasons.push_back({{"level", toString(reason.level)}, {"text", reason.text}});
    }
    j["reasons"] = reasons;
    return j;
}

json provenanceJson(const image::Provenance& record) {
    json j = json::object();
    for (const auto& [key, value] : record.entries()) j[key] = value;
    return j;
}

json toJson(const compare::Result& result, const CompareRecord& record) {
    json j = toJson(result);
    j["provenance"] = provenanceJson(record.provenance);
    const auto input = [](const compare::InputRecord& in) {
        return json{{"path", in.path}, {"sha256", in.sha256}, {"attributes", in.attributes}};
    };
    j["inputs"] = {{"reference", input(record.reference)}, {"test", input(record.test)}};
    return j;
}

std::string jsonText(const nlohmann::json& document, int indent) {
    std::string text = document.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
    return indent < 0 ? text : text + "\n";
}

void writeJson(const compare::Result& result, const std::filesystem::path& path, const CompareRecord* record) {
    std::string text = jsonText(record ? toJson(result, *record) : toJson(result));
    image::writeFileAtomically(path, [&text](std::ofstream& out, const std::filesystem::path&) {
        out << text;
    });
}

}  // namespace shadecheck::report
