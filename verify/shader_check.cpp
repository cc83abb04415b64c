#include "verify/shader_check.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <span>
#include <vector>

#include "compare/number_format.h"
#include "image/aov.h"
#include "raster/user_mutants.h"
#include "shading/precision_budget.h"

namespace shadecheck::verify {
namespace {

namespace aov = image::aov;

// Solves the n x n system a x = b (n <= 4) by Gaussian elimination with partial
// pivoting; false when a pivot vanishes (a column that is a combination of others).
template <std::size_t N>
bool solve(std::array<std::array<double, N>, N> a, std::array<double, N> b, std::size_t n, std::array<double, N>& x) {
    for (std::size_t col = 0; col < n; ++col) {
        std::size_t pivot = col;
        for (std::size_t r = col + 1; r < n; ++r) if (std::abs(a[r][col]) > std::abs(a[pivot][col])) pivot = r;
        if (std::abs(a[pivot][col]) < 1e-12 * (1.0 + std::abs(a[col][col]))) return false;
        std::swap(a[pivot], a[col]);
        std::swap(b[pivot], b[col]);
        for (std::size_t r = col + 1; r < n; ++r) {
            const double f = a[r][col] / a[col][col];
            for (std::size_t k = col; k < n; ++k) a[r][k] -= f * a[col][k];
            b[r] -= f * b[col];
        }
    }
    for (std::size_t i = n; i-- > 0;) {
        double sum = b[i];
        for (std::size_t k = i + 1; k < n; ++k) sum -= a[i][k] * x[k];
        x[i] = sum / a[i][i];
    }
    return true;
}

// Below this RMS error (linear color) there is nothing to explain: a few budgets.
constexpr double negligibleError = 1e-4;
// A fitted coefficient this far from 0 names its term; within missingTolerance of -1,
// the term is missing.
constexpr double termThreshold = 0.02;
constexpr double missingTolerance = 0.05;
// The share of the error the fit must explain before it is said in terms' words.
constexpr double explainedEnough = 0.9;

// The probe's verdict: the case's own gates, the NaN from the probe, the pixels changed.
compare::GateOutcome probeOutcome(std::size_t changed, std::size_t nonFinite, const std::string& firstNonFinite,
                                  bool caseFails) {
    compare::GateOutcome outcome;
    outcome.gate.metric = "probe.unused_light_slots.changed_pixels";
    outcome.gate.op = compare::GateOp::equal;
    outcome.gate.value = 0.0;
    outcome.gate.onBreach = compare::Verdict::warn;
    outcome.gate.origin = "built in (--shader, hw2)";
    outcome.measured = static_cast<double>(changed);
    if (changed == 0) {
        outcome.text = "probe: the hw2 light slots past numused filled with a light: no pixel changed";
        return outcome;
    }
    const bool harmful = caseFails || nonFinite > 0;
    outcome.verdict = harmful ? compare::Verdict::fail : compare::Verdict::warn;
    outcome.text = "probe: the hw2 light slots past numused filled with a light: " + std::to_string(changed) +
                   " pixels changed" + (nonFinite ? ", " + std::to_string(nonFinite) + " NaN or Inf values (the first at " + firstNonFinite + ")" : "") +
                   ": the shader reads lights beyond numused" +
                   (harmful ? " (and the frame with the slots zero fails)"
                            : " (harmless here: the frame with the slots zero passes)");
    return outcome;
}

// A warning the shader check reads from the program's text (not its pixels).
compare::GateOutcome textWarning(std::string metric, std::string text) {
    compare::GateOutcome outcome;
    outcome.gate.metric = std::move(metric);
    outcome.gate.origin = "built in (--shader)";
    outcome.gate.onBreach = compare::Verdict::warn;
    outcome.verdict = compare::Verdict::warn;
    outcome.measured = 1.0;
    outcome.text = std::move(text);
    return outcome;
}

// The pixels the user's pass and ours disagree on coverage: the user's A against our
// objectID (written where our pass drew). Rounding in a vertex shader's own matrix
// products flips a few silhouette pixels at most; a share above this is a misplaced
// vertex, and the term fit is then no guide (the pictures are not of the same points).
constexpr double coverageShare = 0.01;

std::string coverageDiagnosis(const image::Frame& user) {
    const auto a = user.channel(aov::coverage);
    const auto id = user.channel(aov::objectId);
    std::size_t onlyYours = 0;
    std::size_t onlyOurs = 0;
    std::size_t ours = 0;
    for (std::size_t p = 0; p < a.size(); ++p) {
        const bool yours = a[p] == 1.0f;
        const bool our = id[p] != aov::noId;
        ours += our;
        onlyYours += yours && !our;
        onlyOurs += our && !yours;
    }
    if (static_cast<double>(onlyYours + onlyOurs) <= coverageShare * static_cast<double>(std::max<std::size_t>(ours, 1))) {
        return {};
    }
    return "diagnosis: coverage differs: your program draws " + std::to_string(onlyYours) +
           " pixels where the scene's geometry is not and leaves " + std::to_string(onlyOurs) + " of its " +
           std::to_string(ours) + " pixels empty: the vertex shader puts vertices elsewhere (gl_Position = projection * "
           "modelview * vec4(position, 1))";
}

// Whether two frames of the same scene agree within the implementation budget on every
// pixel both cover, and cover the same pixels but for coverageShare of them.
bool sameWithinBudget(const image::Frame& a, const image::Frame& b, double budget) {
    const auto coverA = a.channel(aov::coverage);
    const auto coverB = b.channel(aov::coverage);
    std::size_t differentCoverage = 0;
    std::size_t covered = 0;
    for (std::size_t p = 0; p < coverA.size(); ++p) {
        covered += coverA[p] == 1.0f;
        differentCoverage += coverA[p] != coverB[p];
    }
    if (static_cast<double>(differentCoverage) > coverageShare * static_cast<double>(std::max<std::size_t>(covered, 1))) {
        return false;
    }
    for (std::string_view channel : aov::color) {
        const auto x = a.channel(channel);
        const auto y = b.channel(channel);
        for (std::size_t p = 0; p < x.size(); ++p) {
            if (coverA[p] != 1.0f || coverB[p] != 1.0f) continue;
            if (!(std::abs(static_cast<double>(x[p]) - static_cast<double>(y[p])) <= budget)) return false;
        }
    }
    return true;
}

// The catalog mutants whose frame equals the user's within the budget on this scene.
std::vector<const raster::UserMutant*> matchingBugs(const scenes::Scene& scene, raster::ShaderInterface shaderInterface,
                                                   raster::RasterRenderer& raster, const image::Frame& user) {
    const double budget = shading::implementationErrorBudget(scene.maxShininess(), scene.lightingScale());
    std::vector<const raster::UserMutant*> matched;
    for (const raster::UserMutant& mutant : raster::userMutants(shaderInterface)) {
        const image::Frame frame = raster.renderUserColors(scene, raster::mutantProgram(shaderInterface, mutant));
        if (sameWithinBudget(user, frame, budget)) matched.push_back(&mutant);
    }
    return matched;
}

std::string describeBug(const raster::UserMutant& mutant) {
    return std::string(mutant.name) + " (" + std::string(mutant.description) + ")";
}

}  // namespace

TermFit fitTerms(const scenes::Scene& scene, const image::Frame& user, const image::Frame& tracePhong) {
    TermFit fit;
    const auto userA = user.channel(aov::coverage);
    const auto traceA = tracePhong.channel(aov::coverage);
    const auto userId = user.channel(aov::objectId);
    const auto traceId = tracePhong.channel(aov::objectId);
    // Columns: ambient, emission, diffuse, specular; first the sums for the normal equations.
    constexpr std::size_t n = 4;
    std::array<std::array<double, n>, n> ata{};
    std::array<double, n> atb{};
    double ee = 0.0;
    double lobe = 0.0;
    std::vector<std::array<double, n + 1>> rows;  // kept for the residual
    for (int c = 0; c < 3; ++c) {
        const auto userC = user.channel(aov::color[static_cast<std::size_t>(c)]);
        const auto traceC = tracePhong.channel(aov::color[static_cast<std::size_t>(c)]);
        const auto diffuse = tracePhong.channel(aov::diffuse[static_cast<std::size_t>(c)]);
        const auto specular = tracePhong.channel(aov::specular[static_cast<std::size_t>(c)]);
        for (std::size_t p = 0; p < userC.size(); ++p) {
            if (userA[p] != 1.0f || traceA[p] != 1.0f || userId[p] != traceId[p] || traceId[p] < 0.0f) continue;
            const auto id = static_cast<std::size_t>(traceId[p]);
            if (id >= scene.objects.size()) continue;
            const scenes::Material& m = scene.objects[id].material;
            const double e = static_cast<double>(userC[p]) - static_cast<double>(traceC[p]);
            if (!std::isfinite(e)) continue;
            const std::array<double, n + 1> row{m.ambient[c], m.emission[c], diffuse[p], specular[p], e};
            for (std::size_t i = 0; i < n; ++i) {
                for (std::size_t k = 0; k < n; ++k) ata[i][k] += row[i] * row[k];
                atb[i] += row[i] * e;
            }
            ee += e * e;
            if (specular[p] > 1e-3f) lobe += e * e;
            rows.push_back(row);
        }
    }
    fit.samples = rows.size();
    if (rows.empty()) return fit;
    fit.errorRms = std::sqrt(ee / static_cast<double>(rows.size()));
    fit.lobeShare = ee > 0.0 ? lobe / ee : 0.0;
    if (ee == 0.0) return fit;
    // Ambient and emission proportional everywhere (a scene with one ratio of the two, or
    // no emission) cannot be told apart: fit their sum, or ambient alone.
    const double cosine = ata[0][1] / std::sqrt(ata[0][0] * ata[1][1] + 1e-300);
    std::array<double, n> x{};
    bool solved = false;
    if (ata[1][1] > 0.0 && ata[0][0] > 0.0 && cosine < 0.999) {
        solved = solve<n>(ata, atb, n, x);
    }
    if (!solved) {
        fit.ambientWithEmission = ata[1][1] > 0.0;
        // Columns: ambient + emission, diffuse, specular.
        std::array<std::array<double, 3>, 3> a{};
        std::array<double, 3> b{};
        for (const auto& row : rows) {
            const std::array<double, 3> r{row[0] + row[1], row[2], row[3]};
            for (std::size_t i = 0; i < 3; ++i) {
                for (std::size_t k = 0; k < 3; ++k) a[i][k] += r[i] * r[k];
                b[i] += r[i] * row[4];
            }
        }
        std::array<double, 3> y{};
        if (!solve<3>(a, b, 3, y)) return fit;
        x = {y[0], fit.ambientWithEmission ? y[0] : 0.0, y[1], y[2]};
    }
    fit.ambient = x[0];
    fit.emission = fit.ambientWithEmission || ata[1][1] == 0.0 ? 0.0 : x[1];
    fit.diffuse = x[2];
    fit.specular = x[3];
    double residual = 0.0;
    for (const auto& row : rows) {
        const double model = fit.ambientWithEmission ? x[0] * (row[0] + row[1]) + x[2] * row[2] + x[3] * row[3]
                                                     : x[0] * row[0] + fit.emission * row[1] + x[2] * row[2] + x[3] * row[3];
        residual += (row[4] - model) * (row[4] - model);
    }
    fit.explained = 1.0 - residual / ee;
    return fit;
}

std::string describeFit(const TermFit& fit) {
    if (fit.samples == 0 || fit.errorRms < negligibleError) return {};
    const std::string rms = compare::formatNumber(fit.errorRms);
    if (fit.explained < explainedEnough) {
        std::string text = "diagnosis: the error (RMS " + rms + ") is no multiple of the formula's terms (the best fit "
                           "explains " + compare::formatFixed(100.0 * std::max(fit.explained, 0.0), 2) + "%): the vectors differ (N, L, E or "
                           "H: a missing transform, a normalization, a light's position or direction)";
        if (fit.lobeShare > 0.8) text += "; " + compare::formatFixed(100.0 * fit.lobeShare, 2) + "% of it lies inside the specular lobes";
        return text;
    }
    struct Term {
        const char* name;
        double coefficient;
        const char* where;
    };
    const Term terms[] = {
        {fit.ambientWithEmission ? "ambient + emission" : "ambient", fit.ambient, "on every covered pixel"},
        {"emission", fit.emission, "on every covered pixel"},
        {"diffuse", fit.diffuse, "following N.L"},
        {"specular", fit.specular, "inside the specular lobes"},
    };
    std::string text;
    for (const Term& t : terms) {
        if (std::abs(t.coefficient) < termThreshold) continue;
        text += text.empty() ? "diagnosis: " : "; ";
        if (std::abs(t.coefficient + 1.0) < missingTolerance) {
            text += std::string(t.name) + " is missing: the error equals " + compare::formatFixed(t.coefficient, 2) + " x " + t.name + " " +
                    t.where;
        } else {
            text += std::string(t.name) + " is weighted " + compare::formatFixed(1.0 + t.coefficient, 2) + " instead of 1: the error is " +
                    compare::formatFixed(t.coefficient, 2) + " x " + t.name + " " + t.where;
        }
    }
    if (text.empty()) return {};
    return text + " (the fit explains " + compare::formatFixed(100.0 * fit.explained, 2) + "% of the error, RMS " + rms + ")";
}

void KnownBugTally::add(const std::vector<std::string>& matched, bool failed) {
    ++scenes;
    for (const std::string& name : matched) {
        auto found = std::find_if(counts.begin(), counts.end(), [&](const auto& c) { return c.first == name; });
        if (found == counts.end()) {
            counts.emplace_back(name, 1);
        } else {
            ++found->second;
        }
        if (failed && std::find(explainFailure.begin(), explainFailure.end(), name) == explainFailure.end()) {
            explainFailure.push_back(name);
        }
    }
}

std::string KnownBugTally::summary(raster::ShaderInterface shaderInterface) const {
    std::vector<std::pair<std::string, std::size_t>> named;
    for (const auto& [name, count] : counts) {
        if (std::find(explainFailure.begin(), explainFailure.end(), name) != explainFailure.end()) named.emplace_back(name, count);
    }
    if (named.empty() || scenes < 2) return {};  // one scene: its case says it
    std::stable_sort(named.begin(), named.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    std::string text = "diagnosis over the " + std::to_string(scenes) + " scenes: behaves exactly like ";
    for (std::size_t i = 0; i < named.size(); ++i) {
        std::string described = named[i].first;
        for (const raster::UserMutant& mutant : raster::userMutants(shaderInterface)) {
            if (mutant.name == named[i].first) described = describeBug(mutant);
        }
        text += (i ? "; " : "") + described + " on " + std::to_string(named[i].second) + " of " + std::to_string(scenes) +
                " scenes";
    }
    return text;
}

void addShaderFindings(compare::SuiteCase& c, const scenes::Scene& scene, const raster::UserProgram& program,
                       raster::RasterRenderer& raster, const image::Frame& user, const image::Frame& tracePhong,
                       KnownBugTally* tally) {
    c.notes.push_back("shader " + program.fragment.path + " with " +
                      (program.ownVertex ? program.vertex.path : "the interface's own vertex shader (" + program.vertex.path + ")") +
                      ", " + program.interfaceChoice);
    for (const std::string& name : program.undefinedUniforms) {
        c.gates.push_back(textWarning("shader.undefined_uniform",
                                      "uniform '" + name + "' is declared but the " +
                                          std::string(raster::toString(program.shaderInterface)) +
                                          " interface does not define it: it stays 0 (a renamed interface uniform?)"));
    }
    for (const std::string& read : program.uninitializedReads) {
        // What an undefined value becomes is the driver's: llvmpipe's optimizer may fold
        // it (and the sum it starts) to anything, another GPU's register may hold garbage.
        c.gates.push_back(textWarning("shader.uninitialized_read",
                                      read + ": GLSL leaves its value undefined, so what it starts with depends on the "
                                             "driver and its optimizer (these pixels show only what this one made of it): "
                                             "give it a value where it is declared"));
    }
    const bool fails = c.verdict() == compare::Verdict::fail;
    if (program.shaderInterface == raster::ShaderInterface::hw2 &&
        static_cast<int>(scene.lights.size()) < raster::hw2LightSlots) {
        const image::Frame probe = raster.renderUserColors(scene, program, true);
        std::size_t changed = 0;
        std::size_t nonFinite = 0;
        const std::array<std::span<const float>, 3> before{user.channel(aov::color[0]), user.channel(aov::color[1]),
                                                           user.channel(aov::color[2])};
        const std::array<std::span<const float>, 3> after{probe.channel(aov::color[0]), probe.channel(aov::color[1]),
                                                          probe.channel(aov::color[2])};
        std::string firstNonFinite;
        for (std::size_t p = 0; p < before[0].size(); ++p) {
            bool differs = false;
            for (std::size_t k = 0; k < 3; ++k) {
                // Bits, not values: NaN != NaN, and the same program gives the same bits.
                differs = differs || std::memcmp(&before[k][p], &after[k][p], sizeof(float)) != 0;
                if (!std::isfinite(after[k][p]) && nonFinite++ == 0) {
                    const auto w = static_cast<std::size_t>(probe.width());
                    firstNonFinite = "(" + std::to_string(p % w) + ", " + std::to_string(p / w) + ")";
                }
            }
            changed += differs;
        }
        c.gates.push_back(probeOutcome(changed, nonFinite, firstNonFinite, fails));
    }
    const bool diagnose = c.verdict() != compare::Verdict::pass || fails;
    if (diagnose) {
        const std::string coverage = coverageDiagnosis(user);
        const std::string words = coverage.empty() ? describeFit(fitTerms(scene, user, tracePhong)) : coverage;
        if (!words.empty()) c.notes.push_back(words);
    }
    if (!diagnose && !tally) return;
    const std::vector<const raster::UserMutant*> matched = matchingBugs(scene, program.shaderInterface, raster, user);
    // Only a failing frame is said to be a bug's: a passing one equals every bug that
    // cannot show on this scene (emission missing where nothing emits).
    const bool failing = c.verdict() == compare::Verdict::fail;
    if (failing && !matched.empty()) {
        std::string names;
        for (const raster::UserMutant* m : matched) names += (names.empty() ? "" : ", ") + describeBug(*m);
        c.notes.push_back("diagnosis: behaves exactly like " + names + " on this scene, within the budget");
    }
    if (tally) {
        std::vector<std::string> names;
        for (const raster::UserMutant* m : matched) names.emplace_back(m->name);
        tally->add(names, failing);
    }
}

}  // namespace shadecheck::verify
