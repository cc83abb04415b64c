// Mutation testing of verify's gates: each catalog shading bug planted in the
// rasterizer, every scene verified against references traced once, and the kill
// matrix (mutant x scene) with the first gate that caught each (`shadecheck mutate`).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "compare/gate.h"
#include "image/provenance.h"
#include "raster/mutation.h"
#include "scenes/scene.h"
#include "verify/progress.h"
#include "verify/scene_reading.h"

namespace shadecheck::verify {

// Why one (mutant, scene) cell is killed: the first mode whose case did not pass, and
// the first gate of that case that did not.
struct Kill {
    std::string mode;
    compare::GateOutcome gate;
};

// A mutant on one scene: killed (some mode's case fails), equivalent there (its raster
// frame in every mode is the unmutated one within a tenth of the budget: the bug cannot
// show in this scene, so no gate could catch it), or survived (it changed the picture
// and every gate passed: a hole in the gates).
struct Cell {
    std::optional<Kill> kill;  // nullopt: not killed there, or the scene was not read
    bool equivalent = false;     // judgedChange within equivalenceTolerance
    double largestChange = 0.0;  // of the raster color against the unmutated frame, any mode, any pixel
    double judgedChange = 0.0;   // the same where the implementation gates judge, beyond their allowances
    // Equivalent where the gates judge, though largestChange is beyond the tolerance: the
    // bug moved only pixels no comparison with the tracer can judge.
    bool unjudgedOnly = false;
};

struct MutantRow {
    const raster::Mutation* mutant = nullptr;
    std::vector<Cell> cells;  // one per scene

    std::size_t kills() const;
    bool killed() const { return kills() > 0; }
    bool equivalent() const;  // on every scene: excluded from the kill rate
};

struct MatrixScene {
    std::string label;  // the matrix's name for it, sceneLabels()
    std::string file;
    std::string error;  // why it could not be read (its column is E); empty when it was
    std::string sha256;  // of the file's bytes (provenance.h, sceneProvenance)
};

struct KillMatrix {
    std::vector<MatrixScene> scenes;
    std::size_t baselineCases = 0;
    // Cases the unmutated build fails: a gate that alarms without a bug proves nothing
    // by alarming with one, so no mutant is run when there is any.
    std::vector<std::string> falseAlarms;
    std::vector<MutantRow> rows;
    std::size_t modes = 0;
    double seconds = 0.0;
    image::Provenance provenance;  // the run's (provenance.h, runProvenance)

    std::size_t killed() const;  // mutants killed by some scene
    std::size_t live() const;    // mutants not equivalent on every scene read
    std::size_t unread() const;  // scenes that could not be read
    // Every live mutant is killed by some scene (mutate's exit 0).
    bool complete() const { return falseAlarms.empty() && killed() == live(); }
};

// A tenth of the implementation budget: a raster frame that moved less than that is the
// unmutated frame as far as any gate can tell.
double equivalenceTolerance(const scenes::Scene& scene);

// "analytic/quad-directional" for .../scenes/catalog/analytic/quad-directional.scene:
// the folder and the stem, or the whole path when two scenes of the run share that.
std::vector<std::string> sceneLabels(const std::vector<std::string>& paths);

// The mutants named (all of raster::shadingMutants() when none is). Throws
// std::invalid_argument for an unknown name, listing the catalog.
std::vector<const raster::Mutation*> selectMutants(const std::vector<std::string>& names);

// Runs verify's default cases (every mode, its effects and detectors) on every scene
// read, unmutated and then with each mutant; labels[i] names inputs[i]. A scene that
// could not be read keeps its column, marked with its error, and the others still run.
KillMatrix runKillMatrix(const std::vector<SceneInput>& inputs, const std::vector<std::string>& labels,
                         const std::vector<const raster::Mutation*>& mutants, const StagedProgress& progress = {});

// "implementation.interior.max <= 4.2e-05: measured 0.31 (the implementation budget)":
// the gate and what it measured, the budget's derivation left to docs/PRECISION.md.
std::string describeBreach(const compare::GateOutcome& outcome);

// The matrix for a terminal: X killed, . survived, = equivalent there, E not read, the
// scenes numbered below it, then each mutant's kills and the kill rate.
std::string formatKillMatrix(const KillMatrix& matrix);

// Schema "shadecheck.mutate" version 1; size is the --size asked for (empty: none).
nlohmann::json killMatrixJson(const KillMatrix& matrix, const std::string& size);

}  // namespace shadecheck::verify
