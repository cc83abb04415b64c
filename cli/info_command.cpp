#include "cli/info_command.h"

#include <charconv>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/exit_codes.h"
#include "cli/scene_options.h"
#include "compare/gate.h"
#include "report/json_report.h"
#include "scenes/parser.h"
#include "verify/scene_reading.h"

namespace shadecheck::cli {

namespace {

using nlohmann::json;
using namespace shadecheck::scenes;

// The float's shortest decimal spelling as a double, so 0.7f is written 0.7 rather
// than 0.699999988079071 (it still reads back as the same float).
double readable(float value) {
    char text[32];
    auto end = std::to_chars(text, text + sizeof text, value).ptr;
    *end = '\0';
    return std::strtod(text, nullptr);
}

json toJson(glm::vec3 v) { return json::array({readable(v.x), readable(v.y), readable(v.z)}); }

std::string text(glm::vec3 v) {
    std::ostringstream out;
    out << "(" << v.x << ", " << v.y << ", " << v.z << ")";
    return out.str();
}

std::string dialectLine(const Scene& scene) {
    std::string line(toString(scene.dialect));
    if (scene.dialectSource == DialectSource::defaulted) return line + " (" + std::string(toString(scene.dialectSource)) + ")";
    return line + " (" + std::string(toString(scene.dialectSource)) + ": " + scene.dialectReason + ")";
}

json effectsJson(const Effects& effects) {
    return {{"attenuation", effects.attenuation},
            {"shadows", effects.shadows},
            {"reflection", effects.reflection},
            {"spot_lights", effects.spotLights}};
}

std::string effectsLine(const Effects& effects) {
    auto onOff = [](bool on) { return on ? "on" : "off"; };
    std::ostringstream out;
    out << "attenuation " << onOff(effects.attenuation) << ", shadows " << onOff(effects.shadows)
        << ", reflection " << onOff(effects.reflection) << ", spot lights " << onOff(effects.spotLights);
    return out.str();
}

json sceneJson(const Scene& scene) {
    const Camera& camera = scene.camera;
    json lights = json::array();
    for (const Light& light : scene.lights) {
        json entry = {{"type", toString(light.type)}, {"color", toJson(light.color)},
                      {"line", light.location.line}};
        if (light.type != LightType::directional) {
            entry["position"] = toJson(light.position);
            entry["attenuation"] = toJson(light.attenuation);
        }
        if (light.type == LightType::directional) entry["direction_to_light"] = toJson(light.direction);
        if (light.type == LightType::spot) {
            entry["spot_direction"] = toJson(light.direction);
            entry["spot_cutoff_degrees"] = readable(light.spotCutoffDegrees);
            entry["spot_exponent"] = readable(light.spotExponent);
        }
        lights.push_back(entry);
    }
    json objects = json::array();
    for (const Object& object : scene.objects) {
        const Material& m = object.material;
        json entry = {{"id", object.id},
                      {"kind", toString(object.kind)},
                      {"triangles", object.mesh.triangleCount()},
                      {"line", object.location.line},
                      {"material",
                       {{"ambient", toJson(m.ambient)},
                        {"diffuse", toJson(m.diffuse)},
                        {"specular", toJson(m.specular)},
                        {"emission", toJson(m.emission)},
                        {"shininess", readable(m.shininess)}}}};
        if (object.sphere) entry["analytic_sphere"] = {{"center", toJson(object.sphere->center)}, {"radius", readable(object.sphere->radius)}};
        objects.push_back(entry);
    }
    json expectations = json::array();
    for (const Expectation& e : scene.expectations) {
        expectations.push_back({{"mode", toString(e.mode)}, {"metric", e.metric.text}, {"op", e.op.text},
                                {"value", compare::parseGateBound(e.bound.text)}, {"line", e.location.line}});
    }
    return {{"scene", scene.sourceName},
            {"dialect", toString(scene.dialect)},
            {"dialect_source", toString(scene.dialectSource)},
            {"size", {scene.width, scene.height}},
            {"camera",
             {{"eye", toJson(camera.eye)}, {"center", toJson(camera.center)}, {"up", toJson(camera.up)},
              {"fovy_degrees", readable(camera.fovyDegrees)}, {"near", readable(camera.zNear)}, {"far", readable(camera.zFar)}}},
            {"shading", toString(scene.shading)},
            {"tessellation", scene.tessellationLevel},
            {"max_depth", scene.maxDepth},
            {"lights", lights},
            {"objects", objects},
            {"triangles", scene.triangleCount()},
            {"effects", effectsJson(scene.effects)},
            {"expect", expectations},
            {"output", scene.outputName.empty() ? json(nullptr) : json(scene.outputName)}};
}

void printText(const Scene& scene, std::ostream& out) {
    const Camera& camera = scene.camera;
    auto row = [&out](std::string_view label) -> std::ostream& { return out << std::left << std::setw(13) << label; };
    row("scene") << scene.sourceName << "\n";
    row("dialect") << dialectLine(scene) << "\n";
    row("image") << scene.width << " x " << scene.height << "\n";
    row("camera") << "eye " << text(camera.eye) << ", at " << text(camera.center) << ", up " << text(camera.up)
                  << ", fovy " << camera.fovyDegrees << " deg, near " << camera.zNear << ", far " << camera.zFar
                  << "\n";
    row("shading") << toString(scene.shading) << " (rasterizer default)\n";
    row("tessellation") << scene.tessellationLevel << "\n";
    row("lights") << scene.lights.size() << " (eye space)\n";
    for (std::size_t i = 0; i < scene.lights.size(); ++i) out << "  " << i << "  " << scene.lights[i] << "\n";
    row("objects") << scene.objects.size() << ", " << scene.triangleCount() << " triangles\n";
    for (const Object& object : scene.objects) {
        const Material& m = object.material;
        out << "  " << object << "\n"
            << "     ambient " << text(m.ambient) << " diffuse " << text(m.diffuse) << " specular "
            << text(m.specular) << " emission " << text(m.emission) << " shininess " << m.shininess << "\n";
    }
    row("effects") << effectsLine(scene.effects) << "\n";
    row("output") << (scene.outputName.empty() ? "none (render needs -o)" : scene.outputName + " (render writes it without -o)")
                  << "\n";
    for (const Expectation& e : scene.expectations) {
        row("expect") << toString(e.mode) << " " << e.metric.text << " " << e.op.text << " "
                      << compare::parseGateBound(e.bound.text) << " (line "
                      << e.location.line << ")\n";
    }
}

}  // namespace

void addInfoCommand(CLI::App& app, int& exitCode) {
    auto options = std::make_shared<SceneOptions>();
    auto asJson = std::make_shared<bool>(false);
    CLI::App* command = app.add_subcommand("info", "Print what a scene contains and the effects it calls for");
    options->addTo(*command);
    command->add_flag("--json", *asJson, "Print the same as JSON");
    command->callback([options, asJson, &exitCode] {
        Scene scene = verify::readScene(options->path, options->parseOptions());
        if (*asJson) std::cout << report::jsonText(sceneJson(scene));
        else printText(scene, std::cout);
        exitCode = exitPass;
    });
}

}  // namespace shadecheck::cli
