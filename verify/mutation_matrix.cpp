#include "verify/mutation_matrix.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "compare/gradient_excess.h"
#include "compare/number_format.h"
#include "image/aov.h"
#include "report/json_report.h"
#include "shading/precision_budget.h"
#include "verify/clock.h"
#include "verify/gates.h"
#include "verify/provenance.h"
#include "verify/verifier.h"

namespace shadecheck::verify {

namespace {

using nlohmann::json;

const compare::GateOutcome* firstBreach(const compare::SuiteCase& c) {
    for (const compare::GateOutcome& gate : c.gates) {
        if (gate.verdict != compare::Verdict::pass) return &gate;
    }
    return nullptr;
}

// The frame's R, G, B alone: what the gates read (the term layers follow the color).
image::Frame colorOf(const image::Frame& frame) {
    image::Frame color(frame.width(), frame.height());
    for (std::string_view name : image::aov::color) {
        std::span<const float> from = frame.channel(name);
        std::span<float> to = color.addChannelForOverwrite(std::string(name));
        std::copy(from.begin(), from.end(), to.begin());
    }
    return color;
}

// max |mutated - unmutated| over R, G, B; infinity where either is not finite and they
// differ (a NaN is a change).
double largestDifference(const image::Frame& unmutated, const image::Frame& mutated) {
    double largest = 0.0;
    for (std::string_view name : image::aov::color) {
        std::span<const float> a = unmutated.channel(name);
        std::span<const float> b = mutated.channel(name);
        for (std::size_t i = 0; i < a.size(); ++i) {
            if (a[i] == b[i]) continue;
            const double d = std::fabs(static_cast<double>(b[i]) - static_cast<double>(a[i]));
            largest = std::isfinite(d) ? std::max(largest, d) : std::numeric_limits<double>::infinity();
        }
    }
    return largest;
}

// The mutant's change where the implementation gates can see it: on that comparison's
// interior and continuous seam pixels (classes of trace M against the mutated raster M),
// |mutated - unmutated| beyond what the gate allows any pixel anyway (the picture's slope
// and the specular allowance, compare/gradient_excess.h). A change only on coverage
// pixels (the tracer has no surface there to compare with) or within the slope no gate
// can tell from the engines' own difference.
// anywhere: largestDifference of the two frames, the answer where nothing is classified.
double judgedChange(const image::Frame& unmutatedColor, const CaseFrames& mutated, const compare::SuiteCase& c,
                    double specularRelativeError, double anywhere) {
    const compare::NamedComparison* implementation = c.find("implementation");
    if (!std::isfinite(anywhere) || !implementation || implementation->result.pixelClasses.empty()) return anywhere;
    const compare::PixelClasses& classes = implementation->result.pixelClasses;
    const std::vector<std::string> color(image::aov::color.begin(), image::aov::color.end());
    const compare::ChannelPlanes planes = compare::planesOf(unmutatedColor, mutated.raster, color);
    const std::vector<float> allowance = compare::specularAllowance(mutated.trace, specularRelativeError);
    double change = compare::largestExcess(planes, classes, compare::PixelClass::interior, {}, allowance).value_or(0.0);
    const compare::PixelBuffer<std::uint8_t> continuous = compare::continuousSeams(mutated.trace, mutated.raster, classes);
    if (!continuous.empty()) {
        change = std::max(change, compare::largestExcess(planes, classes, compare::PixelClass::seam, continuous, allowance)
                                      .value_or(0.0));
    }
    return change;
}

std::string matrixTable(const KillMatrix& matrix) {
    const auto& scenes = matrix.scenes;
    std::size_t nameWidth = 6;
    for (const MutantRow& row : matrix.rows) nameWidth = std::max(nameWidth, row.mutant->name.size());
    std::ostringstream out;
    out << "kill matrix: X killed, . survived, = equivalent there (the bug cannot change that scene's raster\n"
           "frames)" << (matrix.unread() > 0 ? ", E not read" : "") << "; columns are the scenes numbered below\n";
    out << std::string(nameWidth, ' ');
    for (std::size_t s = 0; s < scenes.size(); ++s) {
        const std::string number = std::to_string(s + 1);
        out << std::string(number.size() < 3 ? 3 - number.size() : 1, ' ') << number;
    }
    out << "   kills\n";
    for (const MutantRow& row : matrix.rows) {
        out << row.mutant->name << std::string(nameWidth - row.mutant->name.size(), ' ');
        for (std::size_t s = 0; s < row.cells.size(); ++s) {
            const Cell& cell = row.cells[s];
            out << "  " << (!scenes[s].error.empty() ? 'E' : cell.kill ? 'X' : cell.equivalent ? '=' : '.');
        }
        out << "   " << row.kills() << "/" << scenes.size() - matrix.unread()
            << (row.equivalent() ? "  equivalent everywhere" : "") << "\n";
    }
    for (std::size_t s = 0; s < scenes.size(); ++s) {
        const std::string number = std::to_string(s + 1);
        out << std::string(number.size() < 3 ? 3 - number.size() : 0, ' ') << number << "  " << scenes[s].label << "\n";
    }
    return out.str();
}

}  // namespace

std::size_t MutantRow::kills() const {
    return static_cast<std::size_t>(std::count_if(cells.begin(), cells.end(), [](const Cell& c) { return c.kill.has_value(); }));
}

bool MutantRow::equivalent() const {
    return std::all_of(cells.begin(), cells.end(), [](const Cell& c) { return c.equivalent; });
}

std::size_t KillMatrix::killed() const {
    return static_cast<std::size_t>(std::count_if(rows.begin(), rows.end(), [](const MutantRow& r) { return r.killed(); }));
}

std::size_t KillMatrix::unread() const {
    return static_cast<std::size_t>(
        std::count_if(scenes.begin(), scenes.end(), [](const MatrixScene& s) { return !s.error.empty(); }));
}

std::size_t KillMatrix::live() const {
    return static_cast<std::size_t>(std::count_if(rows.begin(), rows.end(), [](const MutantRow& r) { return !r.equivalent(); }));
}

double equivalenceTolerance(const scenes::Scene& scene) { return budgetGate(scene).value / 10.0; }

std::vector<std::string> sceneLabels(const std::vector<std::string>& paths) {
    namespace fs = std::filesystem;
    std::vector<std::string> labels;
    for (const std::string& path : paths) {
        const fs::path p(path);
        const std::string folder = p.parent_path().filename().string();
        labels.push_back(folder.empty() ? p.stem().string() : folder + "/" + p.stem().string());
    }
    for (std::size_t i = 0; i < labels.size(); ++i) {
        for (std::size_t j = 0; j < labels.size(); ++j) {
            if (i != j && labels[i] == labels[j]) labels[i] = paths[i];
        }
    }
    return labels;
}

std::vector<const raster::Mutation*> selectMutants(const std::vector<std::string>& names) {
    std::vector<const raster::Mutation*> selected;
    if (names.empty()) {
        for (const raster::Mutation& m : raster::shadingMutants()) selected.push_back(&m);
        return selected;
    }
    for (const std::string& name : names) {
        const raster::Mutation* m = raster::findMutant(name);
        if (!m) {
            std::string known;
            for (const raster::Mutation& k : raster::shadingMutants()) known += (known.empty() ? "" : ", ") + k.name;
            throw std::invalid_argument("no mutant '" + name + "'; the catalog has " + known);
        }
        selected.push_back(m);
    }
    return selected;
}

KillMatrix runKillMatrix(const std::vector<SceneInput>& inputs, const std::vector<std::string>& labels,
                         const std::vector<const raster::Mutation*>& mutants, const StagedProgress& progress) {
    const Clock::time_point start = Clock::now();
    auto report = [&progress](std::string_view stage, std::size_t done, std::size_t total) {
        if (progress) progress(stage, done, total);
    };
    const VerifySettings settings;  // verify's defaults: every mode, its effects and detectors
    KillMatrix matrix;
    matrix.modes = settings.modes.size();
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        matrix.scenes.push_back({labels.at(i), inputs[i].path, inputs[i].error,
                                 *sceneProvenance(inputs[i].path).find("scene.sha256")});
    }

    // Only the scenes read are traced and run; the others' cells stay empty (and count
    // as equivalent, so that they make no mutant live).
    std::vector<std::optional<SceneReferences>> references(inputs.size());
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        report("mutate: tracing", i, inputs.size());
        if (inputs[i].scene) references[i] = traceReferences(*inputs[i].scene, settings);
    }
    report("mutate: tracing", inputs.size(), inputs.size());

    Verifier verifier;
    matrix.provenance = runProvenance();
    // The unmutated raster color per scene and mode, to tell an equivalent mutant.
    std::vector<std::vector<image::Frame>> baseline(inputs.size());
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        report("mutate: baseline", i, inputs.size());
        if (!inputs[i].scene) continue;
        const auto keepColor = [&baseline, i](const compare::SuiteCase&, const CaseFrames& frames) {
            baseline[i].push_back(colorOf(frames.raster));
        };
        for (const compare::SuiteCase& c : verifier.verify(*inputs[i].scene, *references[i], settings, keepColor)) {
            ++matrix.baselineCases;
            if (const compare::GateOutcome* breach = firstBreach(c)) {
                matrix.falseAlarms.push_back(labels[i] + " [" + c.name + "] " + describeBreach(*breach));
            }
        }
    }
    report("mutate: baseline", inputs.size(), inputs.size());

    if (matrix.falseAlarms.empty()) {
        const std::size_t cellCount = mutants.size() * inputs.size();
        for (std::size_t k = 0; k < mutants.size(); ++k) {
            verifier.rasterizer().setMutation(mutants[k]);
            MutantRow row{mutants[k], {}};
            for (std::size_t s = 0; s < inputs.size(); ++s) {
                report("mutate: mutant x scene", k * inputs.size() + s, cellCount);
                Cell cell;
                if (!inputs[s].scene) {
                    cell.equivalent = true;  // nothing was run there
                    row.cells.push_back(std::move(cell));
                    continue;
                }
                const scenes::Scene& scene = *inputs[s].scene;
                // A cell is killed by its first mode that does not pass; the rest of its
                // modes cannot change that, so they are not rendered.
                for (std::size_t m = 0; m < references[s]->byMode.size() && !cell.kill; ++m) {
                    const auto measureChange = [&](const compare::SuiteCase& verified, const CaseFrames& frames) {
                        const double anywhere = largestDifference(baseline[s][m], frames.raster);
                        cell.largestChange = std::max(cell.largestChange, anywhere);
                        cell.judgedChange = std::max(
                            cell.judgedChange, judgedChange(baseline[s][m], frames, verified,
                                                            shading::specularRelativeBudget(scene.maxShininess()), anywhere));
                    };
                    compare::SuiteCase c = verifier.verifyMode(scene, *references[s], m, settings, measureChange);
                    if (const compare::GateOutcome* breach = firstBreach(c)) cell.kill = Kill{c.name, *breach};
                }
                const double tolerance = equivalenceTolerance(scene);
                cell.equivalent = !cell.kill && cell.judgedChange <= tolerance;
                cell.unjudgedOnly = cell.equivalent && cell.largestChange > tolerance;
                row.cells.push_back(std::move(cell));
            }
            matrix.rows.push_back(std::move(row));
        }
        verifier.rasterizer().setMutation(nullptr);
        report("mutate: mutant x scene", cellCount, cellCount);
    }
    matrix.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return matrix;
}

std::string describeBreach(const compare::GateOutcome& outcome) {
    std::string text = compare::toString(outcome.gate);
    text += outcome.measured ? ": measured " + compare::formatNumber(*outcome.measured, 3) : ": cannot be measured";
    const std::string& origin = outcome.gate.origin;
    if (origin.starts_with("budget")) {
        text += " (the implementation budget)";
    } else if (!origin.empty()) {
        text += " (" + origin + ")";
    }
    return text;
}

std::string formatKillMatrix(const KillMatrix& matrix) {
    std::ostringstream out;
    for (const MatrixScene& s : matrix.scenes) {
        if (!s.error.empty()) out << "ERROR " << s.label << ": not read, not run: " << s.error << "\n";
    }
    if (!matrix.falseAlarms.empty()) {
        out << "FALSE ALARM: the unmutated build fails " << matrix.falseAlarms.size() << " of " << matrix.baselineCases
            << " cases, so a kill would prove nothing; no mutant was run\n";
        for (const std::string& line : matrix.falseAlarms) out << "  " << line << "\n";
        return out.str();
    }
    out << "baseline: the unmutated build passes all " << matrix.baselineCases << " cases ("
        << matrix.scenes.size() - matrix.unread() << " scenes x " << matrix.modes << " modes)\n";
    out << matrixTable(matrix);
    out << "killed by (each scene that kills the mutant, the first mode that fails and its first gate):\n";
    for (const MutantRow& row : matrix.rows) {
        out << "  " << row.mutant->name << ": " << row.mutant->description << "\n";
        if (row.equivalent()) {
            out << "    EQUIVALENT on every scene: it moves no pixel the gates judge by more than a tenth of the budget\n";
        } else if (!row.killed()) {
            out << "    SURVIVED: it changes the picture and no gate catches it\n";
        }
        for (std::size_t s = 0; s < row.cells.size(); ++s) {
            const Cell& cell = row.cells[s];
            if (cell.kill) {
                out << "    " << matrix.scenes[s].label << " [" << cell.kill->mode << "] " << describeBreach(cell.kill->gate)
                    << "\n";
            } else if (!cell.equivalent && matrix.scenes[s].error.empty()) {
                out << "    " << matrix.scenes[s].label << ": survived, the raster color moved by "
                    << compare::formatNumber(cell.judgedChange, 3) << " where the gates judge ("
                    << compare::formatNumber(cell.largestChange, 3) << " anywhere)\n";
            } else if (cell.unjudgedOnly) {
                out << "    " << matrix.scenes[s].label << ": equivalent where the gates judge; it moved only pixels "
                    << "they cannot (coverage, or within the slope), by up to " << compare::formatNumber(cell.largestChange, 3)
                    << "\n";
            }
        }
    }
    const std::size_t live = matrix.live();
    const double percent = live == 0 ? 100.0 : 100.0 * static_cast<double>(matrix.killed()) / static_cast<double>(live);
    out << "kill rate: " << matrix.killed() << "/" << live << " live mutants killed (" << compare::formatFixed(percent, 0)
        << "%; " << matrix.rows.size() - live << " equivalent on every scene) on " << matrix.scenes.size() - matrix.unread()
        << " scenes" << (matrix.unread() > 0 ? " (" + std::to_string(matrix.unread()) + " not read)" : "") << ", in "
        << compare::formatNumber(matrix.seconds, 3) << " s\n";
    return out.str();
}

json killMatrixJson(const KillMatrix& matrix, const std::string& size) {
    json j;
    j["schema"] = "shadecheck.mutate";
    j["version"] = 1;
    j["size"] = size.empty() ? json(nullptr) : json(size);
    j["provenance"] = report::provenanceJson(matrix.provenance);
    j["scenes"] = json::array();
    for (const MatrixScene& s : matrix.scenes) {
        j["scenes"].push_back({{"label", s.label},
                               {"file", s.file},
                               {"sha256", s.sha256},
                               {"error", s.error.empty() ? json(nullptr) : json(s.error)}});
    }
    j["baseline"] = {{"cases", matrix.baselineCases},
                     {"passed", matrix.falseAlarms.empty()},
                     {"falseAlarms", matrix.falseAlarms}};
    j["mutants"] = json::array();
    for (const MutantRow& row : matrix.rows) {
        json m;
        m["name"] = row.mutant->name;
        m["description"] = row.mutant->description;
        m["killed"] = row.killed();
        m["equivalent"] = row.equivalent();
        m["kills"] = row.kills();
        m["cells"] = json::array();
        for (std::size_t s = 0; s < row.cells.size(); ++s) {
            const Cell& c = row.cells[s];
            json cell{{"scene", matrix.scenes[s].label},
                      {"killed", c.kill.has_value()},
                      {"equivalent", c.equivalent},
                      {"largestChange", report::jsonNumber(c.largestChange)},
                      {"judgedChange", report::jsonNumber(c.judgedChange)}};
            if (!matrix.scenes[s].error.empty()) cell["error"] = true;
            if (const auto& kill = c.kill) {
                cell["mode"] = kill->mode;
                cell["gate"] = compare::toString(kill->gate.gate);
                cell["origin"] = kill->gate.gate.origin;
                cell["measured"] = kill->gate.measured ? report::jsonNumber(*kill->gate.measured) : json(nullptr);
            }
            m["cells"].push_back(cell);
        }
        j["mutants"].push_back(m);
    }
    j["killed"] = matrix.killed();
    j["live"] = matrix.live();
    j["total"] = matrix.rows.size();
    j["killRate"] = matrix.live() == 0 ? 1.0 : static_cast<double>(matrix.killed()) / static_cast<double>(matrix.live());
    j["seconds"] = matrix.seconds;
    return j;
}

}  // namespace shadecheck::verify
