// Text formatting of a Result.
#include "report/text_report.h"

#include <charconv>
#include <cstdio>
#include <sstream>

#include "compare/number_format.h"

namespace shadecheck::report {

namespace {

constexpr std::size_t regionsShown = 10;

// printf's %g: what idiff prints (6 significant digits for figures, 3 for percents).
std::string figure(double value, int precision = 6) { return compare::formatNumber(value, precision); }

// A figure that may be missing (an empty class): "n/a".
std::string figure(const std::optional<double>& value, int precision = 6) {
    return value ? compare::formatNumber(*value, precision) : "n/a";
}

// The shortest decimal form that reads back as the same float, as idiff prints pixel
// values ("0.5001" for 0.5f + 1e-4f, where %.8g would say 0.50010002).
std::string shortest(float value) {
    char buffer[64];
    auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
    return error == std::errc{} ? std::string(buffer, end) : figure(value, 9);
}

std::string valueList(const std::vector<float>& values) {
    std::string text;
    for (std::size_t i = 0; i < values.size(); ++i) text += (i ? ", " : "") + shortest(values[i]);
    return text;
}

std::string nameList(const std::vector<std::string>& names) {
    std::string text;
    for (std::size_t i = 0; i < names.size(); ++i) text += (i ? " " : "") + names[i];
    return text.empty() ? "none" : text;
}

std::string location(const compare::MaxError& m) {
    return "(" + std::to_string(m.x) + ", " + std::to_string(m.y) + ", " + m.channel + ")";
}

// "Interior: 1200 pixels, mean 1e-06, rms 2e-06, max 3e-06 @ (4, 5, G), p99 2e-06,
// psnr 113, 0 over fail (0%)"
void classLine(std::ostream& out, std::string_view indent, std::string_view name,
               const compare::ErrorStats& s) {
    out << indent << name << ": " << s.size() << " pixels";
    if (s.nonFinitePixels > 0) out << " (" << s.nonFinitePixels << " with NaN or infinity)";
    if (s.pixels == 0) {
        out << ", no statistics (nothing measured)\n";
        return;
    }
    out << ", mean " << figure(s.mean) << ", rms " << figure(s.rms) << ", max " << figure(s.max->error);
    if (s.max->error > 0) out << " @ " << location(*s.max);
    out << ", p99 " << figure(s.p99) << ", psnr " << figure(s.psnr) << ", " << s.failPixels
        << " over fail (" << figure(s.failPercent, 3) << "%)\n";
}

void idiffBlock(std::ostream& out, const compare::Result& r) {
    const compare::ErrorStats& s = r.overall;
    if (s.pixels > 0) {
        out << "  Mean error = " << figure(s.mean) << '\n';
        out << "  RMS error = " << figure(s.rms) << '\n';
        out << "  Peak SNR = " << figure(s.psnr) << '\n';
        out << "  Max error  = " << figure(s.max->error);
        if (s.max->error > 0) {
            out << " @ " << location(*s.max) << "  values are " << valueList(s.max->reference)
                << " vs " << valueList(s.max->test);
        }
        out << '\n';
        out << "  99th percentile error = " << figure(s.p99) << '\n';
    } else {
        out << "  No pixel measured: no statistics\n";
    }
    out << "  " << s.warnPixels << " pixels (" << figure(s.warnPercent.value_or(0.0), 3) << "%) over "
        << figure(r.thresholds.warn) << '\n';
    out << "  " << s.failPixels << " pixels (" << figure(s.failPercent.value_or(0.0), 3) << "%) over "
        << figure(r.thresholds.fail) << '\n';
    if (s.nonFinitePixels > 0) {
        const compare::NonFiniteValue& v = *s.firstNonFinite;
        out << "  " << s.nonFinitePixels << " pixels with NaN or infinity, first at (" << v.x
            << ", " << v.y << ", " << v.channel << ") in the "
            << (v.inReference ? "reference" : "test") << ": " << shortest(v.value) << '\n';
    }
}

// The term a detector's energies and peaks measure (compare/detector.h, Region).
std::string_view termOf(std::string_view detector) {
    if (detector.ends_with("light_pool")) return "diffuse";
    if (detector == "shadow" || detector == "reflection") return "color";
    return "specular";
}

void detectorBlock(std::ostream& out, std::string_view name, const compare::DetectorResult& d) {
    const std::string_view term = termOf(name);
    out << "  " << name << ": ";
    if (d.count() == 0) out << "none";
    else
        out << d.count() << (d.count() == 1 ? " region, " : " regions, ") << d.pixels
            << " pixels, " << term << " energy lost " << figure(d.energyLost) << ", added "
            << figure(d.energyAdded);
    if (d.ignoredRegions > 0) {
        out << " (" << d.ignoredRegions << " smaller regions, " << d.ignoredPixels
            << " pixels, ignored)";
    }
    out << '\n';
    for (std::size_t i = 0; i < d.regions.size() && i < regionsShown; ++i) {
        const compare::Region& r = d.regions[i];
        out << "    (" << r.minX << ", " << r.minY << ")-(" << r.maxX << ", " << r.maxY
            << "): " << r.pixels << " pixels, peak " << term << " reference "
            << figure(r.peakReferenceSpecular) << ", test " << figure(r.peakTestSpecular) << ", lost "
            << figure(r.energyLost) << ", added " << figure(r.energyAdded) << ", primitives";
        for (const compare::PrimitiveId& id : r.primitives) out << ' ' << id.object << ':' << id.primitive;
        out << '\n';
    }
    if (d.regions.size() > regionsShown) {
        out << "    ... and " << d.regions.size() - regionsShown << " more regions\n";
    }
}

std::string_view verdictWord(compare::Verdict v) {
    switch (v) {
    case compare::Verdict::pass: return "PASS";
    case compare::Verdict::warn: return "WARNING";
    case compare::Verdict::fail: return "FAILURE";
    case compare::Verdict::error: return "ERROR";  // not a comparison's verdict; for completeness
    }
    return "FAILURE";
}

}  // namespace

std::string formatText(const compare::Result& r, std::string_view referenceName,
                       std::string_view testName) {
    std::ostringstream out;
    out << "Comparing \"" << referenceName << "\" and \"" << testName << "\"\n";
    out << "  Channels: " << nameList(r.channels);
    if (!r.onlyInReference.empty() || !r.onlyInTest.empty()) {
        out << " (not compared: only in reference " << nameList(r.onlyInReference)
            << "; only in test " << nameList(r.onlyInTest) << ")";
    }
    out << '\n';
    if (r.classes) {
        const compare::ClassBreakdown& c = *r.classes;
        classLine(out, "  ", "Interior", c.interior);
        for (const auto& [term, stats] : c.interiorTerms) classLine(out, "    ", term, stats);
        // Same mesh: seams (another triangle at the centre); against the true surface: edges.
        if (r.surfaces == compare::SurfaceMatch::sameMesh) classLine(out, "  ", "Seam", c.seam);
        else classLine(out, "  ", "Edge", c.edge);
        classLine(out, "  ", "Coverage", c.coverage);
        classLine(out, "  ", "Background", c.background);
    }
    idiffBlock(out, r);
    for (const auto& [name, found] : compare::regionKinds(r)) detectorBlock(out, name, *found);
    for (const compare::Reason& reason : r.reasons) {
        out << "  " << toString(reason.level) << ": " << reason.text << '\n';
    }
    out << verdictWord(r.verdict) << '\n';
    return out.str();
}

}  // namespace shadecheck::report
