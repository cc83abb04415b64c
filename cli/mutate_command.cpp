#include "cli/mutate_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/exit_codes.h"
#include "cli/progress_bar.h"
#include "cli/scene_options.h"
#include "cli/verify.h"
#include "compare/json_report.h"
#include "image/file_access.h"
#include "raster/mutation.h"
#include "scenes/parser.h"

namespace shadecheck::cli {

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

struct MutateCommandOptions {
    std::vector<std::string> scenes;
    SceneOptions parse;
    std::vector<std::string> mutants;  // empty: the whole catalog
    std::string json;
};

// Why one (mutant, scene) cell is killed: the first mode whose case did not pass, and
// the first gate of that case that did not.
struct Kill {
    std::string mode;
    compare::GateOutcome gate;
};

struct MutantRow {
    const raster::Mutation* mutant = nullptr;
    std::vector<std::optional<Kill>> cells;  // one per scene; nullopt: survived there

    std::size_t kills() const {
        std::size_t n = 0;
        for (const auto& cell : cells) n += cell.has_value();
        return n;
    }
};

// A scene with what the tracer rendered for it, traced once for the whole run.
struct TracedScene {
    scenes::Scene scene;
    std::string label;  // the matrix's name for it
    SceneReferences references;
};

std::string g(double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.3g", value);
    return buffer;
}

// "analytic/quad-directional" for .../scenes/catalog/analytic/quad-directional.scene:
// the folder and the stem, or the whole path when two scenes of the run share that.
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

const compare::GateOutcome* firstBreach(const compare::SuiteCase& c) {
    for (const compare::GateOutcome& gate : c.gates) {
        if (gate.verdict != compare::Verdict::pass) return &gate;
    }
    return nullptr;
}

// "implementation.interior.max <= 4.2e-05: measured 0.31 (the implementation budget)":
// the gate and what it measured, the budget's derivation left to docs/PRECISION.md.
std::string describeBreach(const compare::GateOutcome& outcome) {
    std::string text = compare::toString(outcome.gate);
    text += outcome.measured ? ": measured " + g(*outcome.measured) : ": cannot be measured";
    const std::string& origin = outcome.gate.origin;
    if (origin.starts_with("budget")) {
        text += " (the implementation budget)";
    } else if (!origin.empty()) {
        text += " (" + origin + ")";
    }
    return text;
}

// One mode's case of a scene, against the references traced for it. Verifier::verify
// runs one case per entry of references.byMode, so the frames of that one mode are lent
// to a one-mode SceneReferences, and given back whatever happens (no frame is copied).
compare::SuiteCase verifyMode(Verifier& verifier, TracedScene& traced, std::size_t modeIndex,
                              const VerifySettings& settings) {
    SceneReferences& all = traced.references;
    SceneReferences one{all.traced, std::move(all.exact), std::move(all.exactWithEffects), {}};
    one.byMode.push_back(std::move(all.byMode[modeIndex]));
    struct GiveBack {
        SceneReferences& all;
        SceneReferences& one;
        std::size_t modeIndex;
        ~GiveBack() {
            all.exact = std::move(one.exact);
            all.exactWithEffects = std::move(one.exactWithEffects);
            all.byMode[modeIndex] = std::move(one.byMode.front());
        }
    } giveBack{all, one, modeIndex};
    std::vector<compare::SuiteCase> cases = verifier.verify(traced.scene, one, settings);
    return std::move(cases.front());
}

std::vector<const raster::Mutation*> selectedMutants(const std::vector<std::string>& names) {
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
            throw CLI::ValidationError("--mutants", "no mutant '" + name + "'; the catalog has " + known);
        }
        selected.push_back(m);
    }
    return selected;
}

std::string matrixText(const std::vector<TracedScene>& scenes, const std::vector<MutantRow>& rows) {
    std::size_t nameWidth = 6;
    for (const MutantRow& row : rows) nameWidth = std::max(nameWidth, row.mutant->name.size());
    std::ostringstream out;
    out << "kill matrix: X killed, . survived; columns are the scenes numbered below\n";
    out << std::string(nameWidth, ' ');
    for (std::size_t s = 0; s < scenes.size(); ++s) {
        const std::string number = std::to_string(s + 1);
        out << std::string(number.size() < 3 ? 3 - number.size() : 1, ' ') << number;
    }
    out << "   kills\n";
    for (const MutantRow& row : rows) {
        out << row.mutant->name << std::string(nameWidth - row.mutant->name.size(), ' ');
        for (const auto& cell : row.cells) out << "  " << (cell ? 'X' : '.');
        out << "   " << row.kills() << "/" << scenes.size() << "\n";
    }
    for (std::size_t s = 0; s < scenes.size(); ++s) {
        const std::string number = std::to_string(s + 1);
        out << std::string(number.size() < 3 ? 3 - number.size() : 0, ' ') << number << "  " << scenes[s].label << "\n";
    }
    return out.str();
}

json matrixJson(const MutateCommandOptions& options, const std::vector<TracedScene>& scenes,
                const std::vector<MutantRow>& rows, std::size_t baselineCases,
                const std::vector<std::string>& falseAlarms, double seconds) {
    json j;
    j["schema"] = "shadecheck.mutate";
    j["version"] = 1;
    j["size"] = options.parse.size.empty() ? json(nullptr) : json(options.parse.size);
    j["scenes"] = json::array();
    for (const TracedScene& s : scenes) j["scenes"].push_back({{"label", s.label}, {"file", s.scene.sourceName}});
    j["baseline"] = {{"cases", baselineCases}, {"passed", falseAlarms.empty()}, {"falseAlarms", falseAlarms}};
    j["mutants"] = json::array();
    std::size_t killed = 0;
    for (const MutantRow& row : rows) {
        json m;
        m["name"] = row.mutant->name;
        m["description"] = row.mutant->description;
        m["killed"] = row.kills() > 0;
        m["kills"] = row.kills();
        m["cells"] = json::array();
        for (std::size_t s = 0; s < row.cells.size(); ++s) {
            json cell{{"scene", scenes[s].label}, {"killed", row.cells[s].has_value()}};
            if (const auto& kill = row.cells[s]) {
                cell["mode"] = kill->mode;
                cell["gate"] = compare::toString(kill->gate.gate);
                cell["origin"] = kill->gate.gate.origin;
                cell["measured"] = kill->gate.measured ? compare::jsonNumber(*kill->gate.measured) : json(nullptr);
            }
            m["cells"].push_back(cell);
        }
        killed += row.kills() > 0;
        j["mutants"].push_back(m);
    }
    j["killed"] = killed;
    j["total"] = rows.size();
    j["killRate"] = rows.empty() ? 0.0 : static_cast<double>(killed) / static_cast<double>(rows.size());
    j["seconds"] = seconds;
    return j;
}

}  // namespace

void addMutateCommand(CLI::App& app, int& exitCode) {
    auto options = std::make_shared<MutateCommandOptions>();
    CLI::App* command = app.add_subcommand(
        "mutate",
        "Mutation testing of the gate: plant each catalog shading bug in the rasterizer (the tracer stays the "
        "oracle), run verify's cases on the scenes, print the kill matrix (mutant x scene) and the kill rate; exit 0 "
        "when the unmutated build passes every case and every mutant is killed by some scene, else 2");
    command->add_option("scenes", options->scenes, "Scene files (with their expect lines)")->required();
    options->parse.addParseOptionsTo(*command);
    command->add_option("--mutants", options->mutants, "Only these mutants, by name (default: the whole catalog)")
        ->delimiter(',');
    command->add_option("--json", options->json, "Write the kill matrix as JSON (schema shadecheck.mutate)");
    command->callback([options, &exitCode] {
        const Clock::time_point start = Clock::now();
        const std::vector<const raster::Mutation*> mutants = selectedMutants(options->mutants);
        for (const raster::Mutation* m : mutants) raster::checkEdits(*m);  // a stale mutant fails before any work
        const scenes::ParseOptions parseOptions = options->parse.parseOptions();
        const std::vector<std::string> labels = sceneLabels(options->scenes);
        const VerifySettings settings;  // verify's defaults: every mode, its effects and detectors

        // Every scene is read before anything is rendered: a typo in the last file fails
        // the run at once.
        std::vector<scenes::Scene> parsed;
        for (const std::string& path : options->scenes) parsed.push_back(scenes::parseSceneFile(path, parseOptions));
        std::vector<TracedScene> scenes;
        {
            // Progress on a terminal only (DESIGN.md: long work is quiet in CI).
            ProgressBar progress("mutate: tracing");
            for (std::size_t i = 0; i < parsed.size(); ++i) {
                progress.update(i, parsed.size());
                SceneReferences references = traceReferences(parsed[i], settings);
                scenes.push_back({std::move(parsed[i]), labels[i], std::move(references)});
            }
            progress.update(parsed.size(), parsed.size());
        }

        // The unmutated build first: a case it fails is a false alarm, and a gate that
        // alarms without a bug proves nothing by alarming with one.
        Verifier verifier;
        std::size_t baselineCases = 0;
        std::vector<std::string> falseAlarms;
        {
            ProgressBar progress("mutate: baseline");
            for (std::size_t i = 0; i < scenes.size(); ++i) {
                progress.update(i, scenes.size());
                TracedScene& traced = scenes[i];
                for (const compare::SuiteCase& c : verifier.verify(traced.scene, traced.references, settings)) {
                    ++baselineCases;
                    if (const compare::GateOutcome* breach = firstBreach(c)) {
                        falseAlarms.push_back(traced.label + " [" + c.name + "] " + describeBreach(*breach));
                    }
                }
            }
            progress.update(scenes.size(), scenes.size());
        }
        auto writeJson = [&](const std::vector<MutantRow>& rows) {
            if (options->json.empty()) return;
            const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
            const std::string text =
                matrixJson(*options, scenes, rows, baselineCases, falseAlarms, seconds).dump(2) + "\n";
            image::detail::writeAtomically(options->json,
                                           [&text](std::ofstream& out, const std::filesystem::path&) { out << text; });
        };
        if (!falseAlarms.empty()) {
            std::cout << "FALSE ALARM: the unmutated build fails " << falseAlarms.size() << " of " << baselineCases
                      << " cases, so a kill would prove nothing; no mutant was run\n";
            for (const std::string& line : falseAlarms) std::cout << "  " << line << "\n";
            writeJson({});
            exitCode = exitFail;
            return;
        }
        std::cout << "baseline: the unmutated build passes all " << baselineCases << " cases (" << scenes.size()
                  << " scenes x " << settings.modes.size() << " modes)\n";

        std::vector<MutantRow> rows;
        {
            ProgressBar progress("mutate: mutant x scene");
            const std::size_t cellCount = mutants.size() * scenes.size();
            for (std::size_t k = 0; k < mutants.size(); ++k) {
                const raster::Mutation& mutant = *mutants[k];
                verifier.rasterizer().setMutation(&mutant);
                MutantRow row{&mutant, {}};
                for (TracedScene& traced : scenes) {
                    progress.update(k * scenes.size() + row.cells.size(), cellCount);
                    std::optional<Kill> kill;
                    // A cell is killed by its first mode that does not pass; the rest of
                    // its modes cannot change that, so they are not rendered.
                    for (std::size_t m = 0; m < traced.references.byMode.size() && !kill; ++m) {
                        compare::SuiteCase c = verifyMode(verifier, traced, m, settings);
                        if (const compare::GateOutcome* breach = firstBreach(c)) kill = Kill{c.name, *breach};
                    }
                    row.cells.push_back(std::move(kill));
                }
                rows.push_back(std::move(row));
            }
            verifier.rasterizer().setMutation(nullptr);
            progress.update(cellCount, cellCount);
        }

        std::size_t killed = 0;
        for (const MutantRow& row : rows) killed += row.kills() > 0;
        const double seconds = std::chrono::duration<double>(Clock::now() - start).count();

        std::cout << matrixText(scenes, rows);
        std::cout << "killed by (each scene that kills the mutant, the first mode that fails and its first gate):\n";
        for (const MutantRow& row : rows) {
            std::cout << "  " << row.mutant->name << ": " << row.mutant->description << "\n";
            if (row.kills() == 0) std::cout << "    SURVIVED: no scene kills it; the catalog lacks a scene\n";
            for (std::size_t s = 0; s < row.cells.size(); ++s) {
                if (const auto& kill = row.cells[s]) {
                    std::cout << "    " << scenes[s].label << " [" << kill->mode << "] " << describeBreach(kill->gate)
                              << "\n";
                }
            }
        }
        char rate[32];
        std::snprintf(rate, sizeof rate, "%.0f%%", rows.empty() ? 0.0 : 100.0 * killed / rows.size());
        std::cout << "kill rate: " << killed << "/" << rows.size() << " mutants killed (" << rate << ") on "
                  << scenes.size() << " scenes, in " << g(seconds) << " s\n";

        writeJson(rows);
        exitCode = killed == rows.size() ? exitPass : exitFail;
    });
}

}  // namespace shadecheck::cli
