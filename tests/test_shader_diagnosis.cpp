// The shader diagnosis's term fit (verify/shader_check.h) on frames made by hand: an
// error that is a known multiple of one term must be fitted as that multiple and said
// in that term's words; an error of another shape must not be.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "image/aov.h"
#include "verify/shader_check.h"

namespace {

namespace aov = shadecheck::image::aov;
using shadecheck::image::Frame;
using shadecheck::verify::describeFit;
using shadecheck::verify::fitTerms;

constexpr int width = 32;
constexpr int height = 16;

// Two objects (left and right halves) whose ambient and emission differ in hue, so the
// two constant terms can be told apart; diffuse and specular vary over the picture.
struct Fixture {
    shadecheck::scenes::Scene scene;
    Frame trace = aov::makeRenderFrame(width, height);
    Frame user = aov::makeRenderFrame(width, height);

    Fixture() {
        scene.objects.resize(2);
        scene.objects[0].material.ambient = {0.1f, 0.1f, 0.1f};
        scene.objects[0].material.emission = {0.2f, 0.0f, 0.05f};
        scene.objects[1].material.ambient = {0.05f, 0.1f, 0.02f};
        scene.objects[1].material.emission = {0.0f, 0.0f, 0.0f};
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                const std::size_t p = static_cast<std::size_t>(y * width + x);
                const int id = x < width / 2 ? 0 : 1;
                const auto& m = scene.objects[static_cast<std::size_t>(id)].material;
                for (Frame* f : {&trace, &user}) {
                    f->channel(aov::coverage)[p] = 1.0f;
                    f->channel(aov::objectId)[p] = static_cast<float>(id);
                }
                for (int c = 0; c < 3; ++c) {
                    const float diffuse = 0.3f * std::sin(0.2f * static_cast<float>(x + c)) + 0.3f;
                    const float specular = std::pow(0.5f + 0.5f * std::cos(0.4f * static_cast<float>(y * x)), 8.0f);
                    trace.channel(aov::diffuse[static_cast<std::size_t>(c)])[p] = diffuse;
                    trace.channel(aov::specular[static_cast<std::size_t>(c)])[p] = specular;
                    const float color = m.ambient[c] + m.emission[c] + diffuse + specular;
                    trace.channel(aov::color[static_cast<std::size_t>(c)])[p] = color;
                    user.channel(aov::color[static_cast<std::size_t>(c)])[p] = color;
                }
            }
        }
    }

    // user = trace + k * the per-pixel values of `term` (a callable giving it).
    template <typename Term>
    void addError(float k, Term term) {
        for (int c = 0; c < 3; ++c) {
            auto out = user.channel(aov::color[static_cast<std::size_t>(c)]);
            for (std::size_t p = 0; p < out.size(); ++p) out[p] += k * term(c, p);
        }
    }
};

TEST(ShaderDiagnosis, MissingEmissionIsFittedAsMinusOneEmission) {
    Fixture f;
    f.addError(-1.0f, [&](int c, std::size_t p) {
        return f.scene.objects[static_cast<std::size_t>(f.trace.channel(aov::objectId)[p])].material.emission[c];
    });
    const auto fit = fitTerms(f.scene, f.user, f.trace);
    EXPECT_NEAR(fit.emission, -1.0, 1e-3);
    EXPECT_NEAR(fit.ambient, 0.0, 1e-3);
    EXPECT_NEAR(fit.diffuse, 0.0, 1e-3);
    EXPECT_GT(fit.explained, 0.999);
    EXPECT_NE(describeFit(fit).find("emission is missing: the error equals -1.00 x emission"), std::string::npos)
        << describeFit(fit);
}

TEST(ShaderDiagnosis, HalfTheSpecularIsAWeight) {
    Fixture f;
    f.addError(-0.5f, [&](int c, std::size_t p) { return f.trace.channel(aov::specular[static_cast<std::size_t>(c)])[p]; });
    const auto fit = fitTerms(f.scene, f.user, f.trace);
    EXPECT_NEAR(fit.specular, -0.5, 1e-3);
    EXPECT_NE(describeFit(fit).find("specular is weighted 0.50 instead of 1"), std::string::npos) << describeFit(fit);
}

TEST(ShaderDiagnosis, AnErrorOfAnotherShapeNamesNoTerm) {
    Fixture f;
    // A checkerboard: no sum of the four terms follows it.
    f.addError(0.1f, [](int, std::size_t p) { return ((p % width) + (p / width)) % 2 ? 1.0f : -1.0f; });
    const std::string words = describeFit(fitTerms(f.scene, f.user, f.trace));
    EXPECT_NE(words.find("no multiple of the formula's terms"), std::string::npos) << words;
}

TEST(ShaderDiagnosis, NoErrorSaysNothing) {
    Fixture f;
    EXPECT_EQ(describeFit(fitTerms(f.scene, f.user, f.trace)), "");
}

}  // namespace
