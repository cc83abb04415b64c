// Shading bugs planted on purpose in the rasterizer, for mutation testing of the gate.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace shadecheck::raster {

// One textual change to an embedded shader piece: every occurrence of `find` in the
// piece named `file` becomes `replace`. An edit whose text does not occur is an error
// (applyEdits throws), never a silent no-op: a stale mutant would otherwise test the
// unmutated program and "survive" for the wrong reason.
struct SourceEdit {
    std::string file;     // the piece's path, as embedded: "shading/blinn_phong.glsl"
    std::string find;     // exact text, kept short so that unrelated edits of the file leave it
    std::string replace;
};

// A classic shading bug, planted in the rasterizer only: the tracer stays the oracle,
// so `verify`'s implementation comparison (raster M against trace M) is what must catch
// it. Most bugs are GLSL edits, applied when a program is assembled at load time
// (surfaceSources); the switches below cover the bugs that live in the GL calls or the
// uploads instead. The normal path (no mutation) never reads any of it.
struct Mutation {
    std::string name;         // a word for the command line: "normal-by-modelview"
    std::string description;  // the bug in one line
    std::vector<SourceEdit> edits;
    // glProvokingVertex(GL_FIRST_VERTEX_CONVENTION) instead of GL's (and the tracer's)
    // last vertex: flat shading takes each triangle's color from the wrong corner.
    bool firstProvokingVertex = false;
    // Each triangle's corner k gets the normal of corner k + 1 (mod 3): a vertex normal
    // from the wrong vertex (an index or stride slip when the mesh is unpacked).
    bool rotateTriangleNormals = false;
    // The lights uploaded as the scene file states them (world space) instead of moved
    // to eye space by the view matrix, while the surface is shaded in eye space.
    bool lightsInWorldSpace = false;

    bool changesUploads() const { return rotateTriangleNormals || lightsInWorldSpace; }
};

// The catalog `shadecheck mutate` runs (docs/MUTATION.md says which scene kills each).
std::span<const Mutation> shadingMutants();

// The catalog's mutant of that name; null when there is none.
const Mutation* findMutant(std::string_view name);

// `text` (the embedded piece `file`) with every edit of `mutation` for that file
// applied in order. Throws std::logic_error naming the mutant, the file and the text
// when an edit's `find` does not occur in the text it is applied to.
std::string applyEdits(const Mutation& mutation, std::string_view file, std::string_view text);

// Checks that every edit of the mutation names a piece of the surface programs and
// that its text occurs there (applying the edits in order). Throws std::logic_error as
// applyEdits does, or naming the unknown file.
void checkEdits(const Mutation& mutation);

}  // namespace shadecheck::raster
