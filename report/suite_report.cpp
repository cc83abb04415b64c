// Text, JSON and JUnit renderings of a SuiteReport.
#include "report/suite_report.h"

#include <cstdio>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "compare/number_format.h"
#include "image/atomic_file.h"
#include "report/json_report.h"
#include "report/markup.h"

namespace shadecheck::report {

namespace {

using nlohmann::json;

std::string statsLine(const compare::ErrorStats& s) {
    if (s.size() == 0) return "no pixels";
    std::string line = std::to_string(s.size()) + " px";
    if (!s.max) return line + ", nothing measured";
    line += ", max " + compare::formatNumber(s.max->error, 3) + " @ (" + std::to_string(s.max->x) + ", " + std::to_string(s.max->y) + ")";
    if (s.rms) line += ", rms " + compare::formatNumber(*s.rms, 3);
    if (s.nonFinitePixels > 0) line += ", " + std::to_string(s.nonFinitePixels) + " NaN/Inf";
    return line;
}

std::string comparisonLine(const compare::NamedComparison& c) {
    const compare::Result& r = c.result;
    std::string line = "  " + c.name + " (" + c.testName + " vs " + c.referenceName + "): ";
    if (r.classes) {
        const bool sameMesh = r.surfaces == compare::SurfaceMatch::sameMesh;
        line += "interior " + statsLine(r.classes->interior) + (sameMesh ? "; seam " : "; edge ") +
                statsLine(sameMesh ? r.classes->seam : r.classes->edge) + "; coverage " +
                std::to_string(r.classes->coverage.size()) + " px";
    } else {
        line += "overall " + statsLine(r.overall);
    }
    if (r.artifacts) {
        const compare::Artifacts& a = *r.artifacts;
        line += "; missed highlights " + std::to_string(a.missedHighlight.count()) + ", smeared " +
                std::to_string(a.smearedHighlight.count()) + ", faceting " + std::to_string(a.faceting.count()) +
                ", light pools missed " + std::to_string(a.missedLightPool.count()) + ", smeared " +
                std::to_string(a.smearedLightPool.count());
    }
    if (r.effectChanges) {
        line += "; shadow regions " + std::to_string(r.effectChanges->shadow.count()) + ", reflection regions " +
                std::to_string(r.effectChanges->reflection.count());
    }
    return line;
}

std::string upper(compare::Verdict v) {
    switch (v) {
    case compare::Verdict::pass: return "PASS";
    case compare::Verdict::warn: return "WARN";
    case compare::Verdict::fail: return "FAIL";
    case compare::Verdict::error: return "ERROR";
    }
    return "FAIL";
}

double totalMs(const compare::SuiteCase& c) {
    double total = 0.0;
    for (const auto& [stage, ms] : c.timingsMs) total += ms;
    return total;
}

json gateJson(const compare::GateOutcome& o) {
    return {{"comparison", o.gate.comparison},
            {"metric", o.gate.metric},
            {"op", toString(o.gate.op)},
            {"value", jsonNumber(o.gate.value)},
            {"on_breach", toString(o.gate.onBreach)},
            {"origin", o.gate.origin},
            {"measured", o.measured ? jsonNumber(*o.measured) : json(nullptr)},
            {"verdict", toString(o.verdict)},
            {"text", o.text}};
}

std::string seconds(double ms) { return compare::formatFixed(ms / 1000.0, 3); }

}  // namespace

std::string formatSuiteText(const compare::SuiteReport& report) {
    std::ostringstream out;
    for (const compare::SuiteCase& c : report.cases) {
        compare::Verdict verdict = c.verdict();
        out << upper(verdict) << "  " << c.suite << " [" << c.name << "]\n";
        if (!c.error.empty()) out << "  not run: " << c.error << "\n";
        for (const compare::NamedComparison& comparison : c.comparisons) out << comparisonLine(comparison) << "\n";
        for (const compare::GateOutcome& gate : c.gates) {
            out << "  " << (gate.verdict == compare::Verdict::pass ? "ok  " : upper(gate.verdict)) << " " << gate.text << "\n";
        }
        for (const std::string& note : c.notes) out << "  note: " << note << "\n";
        if (!c.timingsMs.empty()) {
            out << "  time:";
            for (const auto& [stage, ms] : c.timingsMs) out << " " << stage << " " << compare::formatNumber(ms, 3) << " ms";
            out << "\n";
        }
    }
    for (const std::string& note : report.notes) out << note << "\n";
    using compare::Verdict;
    out << upper(report.verdict()) << ": " << report.cases.size() << " cases, " << report.count(Verdict::pass)
        << " passed, " << report.count(Verdict::warn) << " warned, " << report.count(Verdict::fail) << " failed";
    if (const std::size_t notRun = report.count(Verdict::error)) out << ", " << notRun << " not run (input error)";
    out << "\n";
    return out.str();
}

nlohmann::json toJson(const compare::SuiteReport& report) {
    json cases = json::array();
    for (const compare::SuiteCase& c : report.cases) {
        json comparisons = json::object();
        for (const compare::NamedComparison& comparison : c.comparisons) {
            comparisons[comparison.name] = {{"reference", comparison.referenceName},
                                            {"test", comparison.testName},
                                            {"result", toJson(comparison.result)}};
        }
        json gates = json::array();
        for (const compare::GateOutcome& gate : c.gates) gates.push_back(gateJson(gate));
        json timings = json::object();
        for (const auto& [stage, ms] : c.timingsMs) timings[stage] = jsonNumber(ms);
        cases.push_back({{"suite", c.suite},
                         {"name", c.name},
                         {"verdict", toString(c.verdict())},
                         {"error", c.error.empty() ? json(nullptr) : json(c.error)},
                         {"comparisons", comparisons},
                         {"gates", gates},
                         {"timings_ms", timings},
                         {"notes", c.notes},
                         {"provenance", provenanceJson(c.provenance)}});
    }
    return {{"schema", suiteSchemaName},
            {"version", suiteSchemaVersion},
            {"verdict", toString(report.verdict())},
            {"provenance", provenanceJson(report.provenance)},
            {"notes", report.notes},
            {"cases", cases}};
}

std::string junitSuiteName(const std::string& suite, const std::filesystem::path& root) {
    namespace fs = std::filesystem;
    if (root.empty()) return suite;
    // The folders resolved (getcwd() gives the working directory resolved), the file's
    // own name kept as given.
    std::error_code error;
    const fs::path absolute = fs::absolute(suite, error);
    if (error) return suite;
    const fs::path folder = fs::weakly_canonical(absolute.parent_path(), error);
    if (error) return suite;
    const fs::path base = fs::weakly_canonical(fs::absolute(root, error), error);
    if (error) return suite;
    const fs::path relative = (folder / absolute.filename()).lexically_relative(base);
    return relative.empty() ? suite : relative.generic_string();
}

std::string toJunitXml(const compare::SuiteReport& report, const JunitOptions& options) {
    using compare::Verdict;
    // Suites in order of first appearance, each with its cases.
    std::vector<std::string> suites;
    std::map<std::string, std::vector<const compare::SuiteCase*>> casesOf;
    for (const compare::SuiteCase& c : report.cases) {
        if (!casesOf.count(c.suite)) suites.push_back(c.suite);
        casesOf[c.suite].push_back(&c);
    }
    double allMs = 0.0;
    for (const compare::SuiteCase& c : report.cases) allMs += totalMs(c);
    std::ostringstream out;
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out << "<testsuites name=\"shadecheck verify\" tests=\"" << report.cases.size() << "\" failures=\""
        << report.count(Verdict::fail) << "\" errors=\"" << report.count(Verdict::error) << "\" time=\""
        << seconds(allMs) << "\">\n";
    for (const std::string& suite : suites) {
        const std::vector<const compare::SuiteCase*>& cases = casesOf[suite];
        const std::string name = escapeMarkup(junitSuiteName(suite, options.root));
        std::size_t suiteFailures = 0, suiteErrors = 0;
        double suiteMs = 0.0;
        // The run's record, then each case's (named by its mode), then a warned case's
        // warnings: testcase has no properties of its own in Jenkins' schema.
        std::string properties;
        const auto property = [&](const std::string& key, const std::string& value) {
            properties += "      <property name=\"" + escapeMarkup(key) + "\" value=\"" + escapeMarkup(value) + "\"/>\n";
        };
        for (const auto& [key, value] : report.provenance.entries()) property("shadecheck.provenance." + key, value);
        for (const compare::SuiteCase* c : cases) {
            for (const auto& [key, value] : c->provenance.entries()) {
                property("shadecheck.provenance." + c->name + "." + key, value);
            }
        }
        for (const compare::SuiteCase* c : cases) {
            suiteFailures += c->verdict() == Verdict::fail;
            suiteErrors += c->verdict() == Verdict::error;
            suiteMs += totalMs(*c);
            if (c->verdict() != Verdict::warn) continue;
            std::string warnings;
            for (const compare::GateOutcome& gate : c->gates) {
                if (gate.verdict == Verdict::warn) warnings += (warnings.empty() ? "" : "; ") + gate.text;
            }
            property("shadecheck.warning." + c->name, warnings);
        }
        out << "  <testsuite name=\"" << name << "\" tests=\"" << cases.size() << "\" failures=\"" << suiteFailures
            << "\" errors=\"" << suiteErrors << "\" skipped=\"0\" time=\"" << seconds(suiteMs) << "\">\n";
        if (!properties.empty()) out << "    <properties>\n" << properties << "    </properties>\n";
        for (const compare::SuiteCase* c : cases) {
            out << "    <testcase classname=\"" << name << "\" name=\"" << escapeMarkup(c->name) << "\" time=\""
                << seconds(totalMs(*c)) << "\">\n";
            if (!c->error.empty()) {
                out << "      <error type=\"input\" message=\"" << escapeMarkup(c->error) << "\">"
                    << escapeMarkup(c->error) << "</error>\n";
                out << "    </testcase>\n";
                continue;
            }
            std::string failed, warned;
            std::size_t failedCount = 0;
            for (const compare::GateOutcome& gate : c->gates) {
                if (gate.verdict == Verdict::fail) {
                    failed += gate.text + "\n";
                    ++failedCount;
                }
                if (gate.verdict == Verdict::warn) warned += "WARNING: " + gate.text + "\n";
            }
            if (failedCount > 0) {
                out << "      <failure type=\"gate\" message=\"" << failedCount << " gate"
                    << (failedCount == 1 ? "" : "s") << " failed\">" << escapeMarkup(failed) << "</failure>\n";
            }
            std::string log = warned;
            for (const compare::NamedComparison& comparison : c->comparisons) log += comparisonLine(comparison) + "\n";
            for (const std::string& note : c->notes) log += "note: " + note + "\n";
            out << "      <system-out>" << escapeMarkup(log) << "</system-out>\n";
            out << "    </testcase>\n";
        }
        out << "  </testsuite>\n";
    }
    out << "</testsuites>\n";
    return out.str();
}

void writeSuiteJson(const compare::SuiteReport& report, const std::filesystem::path& path) {
    image::writeTextFileAtomically(path, jsonText(toJson(report)));
}

void writeJunit(const compare::SuiteReport& report, const std::filesystem::path& path, const JunitOptions& options) {
    image::writeTextFileAtomically(path, toJunitXml(report, options));
}

}  // namespace shadecheck::report
