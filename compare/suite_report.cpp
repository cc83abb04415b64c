// Text, JSON and JUnit renderings of a SuiteReport.
#include "compare/suite_report.h"

#include <cstdio>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "compare/json_report.h"
#include "compare/markup.h"
#include "image/file_access.h"

namespace shadecheck::compare {

namespace {

using nlohmann::json;

std::string g(double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.3g", value);
    return buffer;
}

std::string statsLine(const ErrorStats& s) {
    if (s.size() == 0) return "no pixels";
    std::string line = std::to_string(s.size()) + " px";
    if (!s.max) return line + ", nothing measured";
    line += ", max " + g(s.max->error) + " @ (" + std::to_string(s.max->x) + ", " + std::to_string(s.max->y) + ")";
    if (s.rms) line += ", rms " + g(*s.rms);
    if (s.nonFinitePixels > 0) line += ", " + std::to_string(s.nonFinitePixels) + " NaN/Inf";
    return line;
}

std::string comparisonLine(const NamedComparison& c) {
    const Result& r = c.result;
    std::string line = "  " + c.name + " (" + c.testName + " vs " + c.referenceName + "): ";
    if (r.classes) {
        line += "interior " + statsLine(r.classes->interior) + "; edge " + statsLine(r.classes->edge) +
                "; coverage " + std::to_string(r.classes->coverage.size()) + " px";
    } else {
        line += "overall " + statsLine(r.overall);
    }
    if (r.artifacts) {
        const Artifacts& a = *r.artifacts;
        line += "; missed highlights " + std::to_string(a.missedHighlight.count()) + ", smeared " +
                std::to_string(a.smearedHighlight.count()) + ", faceting " + std::to_string(a.faceting.count());
    }
    return line;
}

std::string upper(Verdict v) { return v == Verdict::pass ? "PASS" : v == Verdict::warn ? "WARN" : "FAIL"; }

double totalMs(const SuiteCase& c) {
    double total = 0.0;
    for (const auto& [stage, ms] : c.timingsMs) total += ms;
    return total;
}

json gateJson(const GateOutcome& o) {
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

std::string seconds(double ms) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3f", ms / 1000.0);
    return buffer;
}

void writeText(const std::string& text, const std::filesystem::path& path) {
    image::detail::writeAtomically(path, [&text](std::ofstream& out, const std::filesystem::path&) { out << text; });
}

}  // namespace

std::string formatSuiteText(const SuiteReport& report) {
    std::ostringstream out;
    std::map<Verdict, int> counts;
    for (const SuiteCase& c : report.cases) {
        Verdict verdict = c.verdict();
        ++counts[verdict];
        out << upper(verdict) << "  " << c.suite << " [" << c.name << "]\n";
        for (const NamedComparison& comparison : c.comparisons) out << comparisonLine(comparison) << "\n";
        for (const GateOutcome& gate : c.gates) {
            out << "  " << (gate.verdict == Verdict::pass ? "ok  " : upper(gate.verdict)) << " " << gate.text << "\n";
        }
        for (const std::string& note : c.notes) out << "  note: " << note << "\n";
        if (!c.timingsMs.empty()) {
            out << "  time:";
            for (const auto& [stage, ms] : c.timingsMs) out << " " << stage << " " << g(ms) << " ms";
            out << "\n";
        }
    }
    out << upper(report.verdict()) << ": " << report.cases.size() << " cases, " << counts[Verdict::pass]
        << " passed, " << counts[Verdict::warn] << " warned, " << counts[Verdict::fail] << " failed\n";
    return out.str();
}

nlohmann::json toJson(const SuiteReport& report) {
    json cases = json::array();
    for (const SuiteCase& c : report.cases) {
        json comparisons = json::object();
        for (const NamedComparison& comparison : c.comparisons) {
            comparisons[comparison.name] = {{"reference", comparison.referenceName},
                                            {"test", comparison.testName},
                                            {"result", toJson(comparison.result)}};
        }
        json gates = json::array();
        for (const GateOutcome& gate : c.gates) gates.push_back(gateJson(gate));
        json timings = json::object();
        for (const auto& [stage, ms] : c.timingsMs) timings[stage] = jsonNumber(ms);
        cases.push_back({{"suite", c.suite},
                         {"name", c.name},
                         {"verdict", toString(c.verdict())},
                         {"comparisons", comparisons},
                         {"gates", gates},
                         {"timings_ms", timings},
                         {"notes", c.notes}});
    }
    return {{"schema", suiteSchemaName},
            {"version", suiteSchemaVersion},
            {"verdict", toString(report.verdict())},
            {"cases", cases}};
}

std::string toJunitXml(const SuiteReport& report) {
    // Suites in order of first appearance, each with its cases.
    std::vector<std::string> suites;
    std::map<std::string, std::vector<const SuiteCase*>> casesOf;
    for (const SuiteCase& c : report.cases) {
        if (!casesOf.count(c.suite)) suites.push_back(c.suite);
        casesOf[c.suite].push_back(&c);
    }
    std::size_t failures = 0;
    double allMs = 0.0;
    for (const SuiteCase& c : report.cases) {
        failures += c.verdict() == Verdict::fail;
        allMs += totalMs(c);
    }
    std::ostringstream out;
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out << "<testsuites name=\"shadecheck verify\" tests=\"" << report.cases.size() << "\" failures=\"" << failures
        << "\" errors=\"0\" time=\"" << seconds(allMs) << "\">\n";
    for (const std::string& suite : suites) {
        const std::vector<const SuiteCase*>& cases = casesOf[suite];
        std::size_t suiteFailures = 0;
        double suiteMs = 0.0;
        for (const SuiteCase* c : cases) {
            suiteFailures += c->verdict() == Verdict::fail;
            suiteMs += totalMs(*c);
        }
        out << "  <testsuite name=\"" << escapeMarkup(suite) << "\" tests=\"" << cases.size() << "\" failures=\""
            << suiteFailures << "\" errors=\"0\" skipped=\"0\" time=\"" << seconds(suiteMs) << "\">\n";
        for (const SuiteCase* c : cases) {
            out << "    <testcase classname=\"" << escapeMarkup(suite) << "\" name=\"" << escapeMarkup(c->name)
                << "\" time=\"" << seconds(totalMs(*c)) << "\">\n";
            std::string failed, warned;
            std::size_t failedCount = 0;
            for (const GateOutcome& gate : c->gates) {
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
            for (const NamedComparison& comparison : c->comparisons) log += comparisonLine(comparison) + "\n";
            for (const std::string& note : c->notes) log += "note: " + note + "\n";
            out << "      <system-out>" << escapeMarkup(log) << "</system-out>\n";
            out << "    </testcase>\n";
        }
        out << "  </testsuite>\n";
    }
    out << "</testsuites>\n";
    return out.str();
}

void writeSuiteJson(const SuiteReport& report, const std::filesystem::path& path) {
    writeText(toJson(report).dump(2) + "\n", path);
}

void writeJunit(const SuiteReport& report, const std::filesystem::path& path) { writeText(toJunitXml(report), path); }

}  // namespace shadecheck::compare
