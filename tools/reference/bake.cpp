// ppom-bake: the displaced micro-mesh of a cooked glTF as a plain glTF: a fallback / LOD mesh for
// engines without the shader pack, and the input for checks by other renderers.
#include <cstdio>

#include <CLI/CLI.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "micromesh.h"
#include "ppom_cli/exit_codes.h"
#include "ppom_cli/memory_budget.h"
#include "ppom_cli/version.h"
#include "sample.h"

using ppom::cli::Exit;
using ppom::cli::exitStatus;

int main(int argc, char** argv)
{
    std::string input, output;
    double texelsPerEdge = 1.0;
    CLI::App app{"ppom-bake: writes the displaced surface of a cooked glTF as an ordinary triangle mesh"};
    app.add_option("-i,--input", input, "cooked .gltf or .glb")->required();
    app.add_option("-o,--output", output, "output .glb or .gltf")->required();
    app.add_option("--texels-per-edge", texelsPerEdge, "micro-triangle edge length in height texels (default 1)");
    ppom::LoadOptions options;
    ppom::cli::addMemoryBudgetOption(app, options.memoryBudget);
    app.set_version_flag("--version", ppom::cli::versionText("ppom-bake"), "print the tool and format versions");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return exitStatus(app.exit(e) == 0 ? Exit::Ok : Exit::Usage);
    }
    ppom::LoadResult loaded = ppom::loadCookedScene(input, options);
    if (!loaded.ok) {
        std::fprintf(stderr, "Error: %s\n", loaded.error.c_str());
        return exitStatus(Exit::Load);
    }
    ppom::CookedScene micro = ppom::reference::displacedMicroMesh(loaded.scene, {texelsPerEdge, 512, ppom::reference::MicroLayout::Uniform});
    // One mesh in world space: every primitive's micro-mesh with its node transform applied.
    ppom::samples::Mesh mesh;
    glm::vec4 color(0.8f, 0.8f, 0.8f, 1.0f);
    for (const ppom::Instance& instance : micro.instances) {
        const ppom::Primitive& p = micro.primitives[instance.primitive];
        glm::mat4 model = glm::make_mat4(instance.model);
        glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(model)));
        uint32_t base = uint32_t(mesh.positions.size());
        for (size_t v = 0; v < p.vertexCount(); ++v) {
            mesh.positions.push_back(glm::vec3(model * glm::vec4(glm::make_vec3(&p.positions[v * 3]), 1.0f)));
            mesh.normals.push_back(glm::normalize(normalMatrix * glm::make_vec3(&p.normals[v * 3])));
            mesh.uvs.push_back(glm::make_vec2(&p.uvs[v * 2]));
        }
        for (uint32_t i : p.indices) mesh.indices.push_back(base + i);
        if (p.material >= 0) color = glm::make_vec4(micro.materials[size_t(p.material)].baseColor);
    }
    try {
        ppom::cook::writeAsset(ppom::cook::meshAsset(mesh, "baked", glm::vec3(color)), output);
    } catch (const ppom::cook::CookError& e) {
        std::fprintf(stderr, "Error: %s\n", e.message.c_str());
        return exitStatus(Exit::Write);
    }
    std::printf("baked: %zu triangles, %zu vertices\n", mesh.indices.size() / 3, mesh.positions.size());
    return exitStatus(Exit::Ok);
}
