#include "reference.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <string>
#include <thread>

#include "core/environment_faces.h"
#include "core/tangents.h"
#include "displacement.h"
#include "environment_cube.h"
#include "exact_shapes.h"
#include "lookup_verifier.h"
#include "materials.h"
#include "parallel.h"

namespace texmap::reference {

namespace {

bool isFinite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

Status checkMesh(const Mesh& mesh, const std::string& where) {
    if (mesh.indices.size() % 3 != 0)
        return makeError(where + ": index count is not a multiple of 3");
    if (mesh.normals.size() != mesh.positions.size())
        return makeError(where + ": needs one normal per position");
    if (mesh.groups.size() != mesh.triangleCount())
        return makeError(where + ": needs one group per triangle");
    for (uint32_t index : mesh.indices)
        if (index >= mesh.positions.size())
            return makeError(where + ": index " + std::to_string(index) + " out of range");
    return Ok{};
}

}  // namespace

glm::dvec2 latLongCoordinates(const glm::dvec3& direction) {
    const glm::dvec3 d = glm::normalize(direction);
    return {0.5 + std::atan2(d.x, -d.z) / (2.0 * std::numbers::pi),
            std::acos(std::clamp(d.y, -1.0, 1.0)) / std::numbers::pi};
}

glm::dvec3 sampleLatLong(const Frame& image, double u, double v) {
    const int w = image.width, h = image.height;
    const double x = u * w - 0.5, y = v * h - 0.5;
    const double fx = std::floor(x), fy = std::floor(y);
    const double ax = x - fx, ay = y - fy;
    const int64_t i0 = int64_t(fx), j0 = int64_t(fy);
    auto wrap = [w](int64_t i) { return int(((i % w) + w) % w); };
    auto clampRow = [h](int64_t j) { return int(std::clamp<int64_t>(j, 0, h - 1)); };
    const int xs[2] = {wrap(i0), wrap(i0 + 1)};
    const int ys[2] = {clampRow(j0), clampRow(j0 + 1)};
    auto texel = [&](int i, int j) { return glm::dvec3(glm::vec3(image.at(xs[i], ys[j]))); };
    const glm::dvec3 top = (1.0 - ax) * texel(0, 0) + ax * texel(1, 0);
    const glm::dvec3 bottom = (1.0 - ax) * texel(0, 1) + ax * texel(1, 1);
    return (1.0 - ay) * top + ay * bottom;
}

uint32_t hitRegion(uint32_t object, uint32_t group, uint32_t materialRegion) {
    constexpr uint64_t kHitIds = (uint64_t(1) << 24) - 2;  // 1 .. 2^24 - 2; 2^24 - 1 is mixed
    return 1 + uint32_t(hashValues({object, group, materialRegion}) % kHitIds);
}

Result<Tracer> Tracer::create(const Scene& scene, const Frame* environment, int threads,
                              bool exactShapes) {
    Tracer tracer;
    const Camera& c = scene.camera;
    tracer.camera_ = c;
    const glm::dvec3 towards = c.target - c.position;
    const glm::dvec3 side = glm::cross(towards, c.up);
    if (!isFinite(c.position) || !isFinite(towards) || glm::length(towards) == 0.0 ||
        glm::length(side) == 0.0 || !isFinite(side))
        return makeError("camera: position, target and up do not define a view");
    if (!(c.fovYDegrees > 0.0 && c.fovYDegrees < 180.0))
        return makeError("camera: vertical field of view must be in (0, 180) degrees");
    if (!(c.nearPlane >= 0.0 && c.farPlane >= c.nearPlane))
        return makeError("camera: need 0 <= near <= far");
    // f = normalize(target - position), r = normalize(cross(f, up)), u = cross(r, f).
    tracer.forward_ = glm::normalize(towards);
    tracer.right_ = glm::normalize(glm::cross(tracer.forward_, c.up));
    tracer.up_ = glm::cross(tracer.right_, tracer.forward_);
    tracer.tanHalfFovY_ = std::tan(glm::radians(c.fovYDegrees) / 2.0);

    tracer.materials_ = scene.materials;
    tracer.lights_ = scene.lights;
    tracer.ambient_ = scene.ambient;
    tracer.environment_ = scene.environment;
    if (!scene.environment.image.empty()) {
        if (!environment)
            return makeError("environment image \"" + scene.environment.image +
                             "\" is set but no image was given to the reference renderer");
        if (environment->width <= 0 || environment->height <= 0 ||
            environment->rgba.size() != size_t(environment->width) * environment->height)
            return makeError("environment image \"" + scene.environment.image + "\" is empty");
        tracer.environmentImage_ = environment;
    }
    // Environment mapping: the cube only where a material reflects (environment_cube.h).
    if (sceneReflects(scene) && scene.environment.cube.source == CubeSource::Surroundings) {
        // The faces rendered by the reference itself (no bounds here: SampleBounds adds them).
        Options faces;
        faces.threads = threads;
        faces.environment = environment;
        faces.positionTolerance = 0.0;
        faces.footprintBounds = false;
        TEXMAP_TRY_ASSIGN(SurroundingsCube cube, cubeFromSurroundings(scene, faces));
        tracer.environmentCube_ = std::make_shared<const Texture>(std::move(cube.value));
    } else if (sceneReflects(scene)) {
        if (!tracer.environmentImage_)
            return makeError("a material reflects but the scene has no environment image");
        tracer.environmentCube_ = std::make_shared<const Texture>(
            cubeFromPanorama(*environment, scene.environment.cube.size, threads));
    }

    if (scene.objects.size() >= std::numeric_limits<uint32_t>::max())
        return makeError("too many objects");
    std::vector<bool> checked(scene.materials.size(), false);
    std::vector<BvhTriangle> triangles;
    std::map<const Mesh*, std::shared_ptr<const std::vector<glm::vec4>>> tangents;
    std::map<std::pair<const Mesh*, size_t>, std::shared_ptr<const Mesh>> displaced;
    // The materials' data first: displacement reads the height maps and the noise tables.
    if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
    auto materialContext =
        std::make_shared<const MaterialContext>(MaterialContext::create(scene, threads));
    if (!materialContext->error.empty()) return makeError(materialContext->error);
    TEXMAP_TRY_ASSIGN(BumpTextures bumpTextureSet, BumpTextures::create(scene));
    auto bumpTextures = std::make_shared<const BumpTextures>(std::move(bumpTextureSet));
    for (size_t o = 0; o < scene.objects.size(); ++o) {
        const SceneObject& object = scene.objects[o];
        const std::string where = "object " + std::to_string(o) + " (\"" + object.name + "\")";
        if (!object.mesh) return makeError(where + ": has no mesh");
        TEXMAP_TRY(checkMesh(*object.mesh, where));
        if (object.material >= scene.materials.size())
            return makeError(where + ": material index " + std::to_string(object.material) +
                             " out of range");
        if (!checked[object.material]) {
            TEXMAP_TRY(checkMaterial(scene.materials[object.material]));
            checked[object.material] = true;
        }
        const glm::dmat3 linear(object.model);
        const double det = glm::determinant(linear);
        if (!(det != 0.0) || !std::isfinite(det))
            return makeError(where + ": model matrix is not invertible");

        Object prepared;
        prepared.mesh = object.mesh;
        const MaterialDesc& material = scene.materials[object.material];
        if (material.surface.displacement.enabled) {
            // Displacement: the refined, displaced mesh (displacement.h) in the base's place,
            // one per (mesh, material).
            auto& cached = displaced[{object.mesh.get(), object.material}];
            if (!cached) {
                auto& base = tangents[object.mesh.get()];
                if (!base)
                    base =
                        std::make_shared<const std::vector<glm::vec4>>(meshTangents(*object.mesh));
                const std::shared_ptr<const Texture>& height =
                    bumpTextures->textures[object.material];
                cached = displacedMesh(*object.mesh, *base, material.surface, height.get(),
                                       materialContext->noise.get());
            }
            prepared.mesh = cached;
        }
        prepared.model = object.model;
        prepared.inverseLinear = glm::inverse(linear);
        prepared.normalMatrix = glm::transpose(prepared.inverseLinear);
        prepared.material = object.material;
        prepared.exact = exactShapes ? exactShape(*prepared.mesh, material) : MeshShape::Triangles;
        // The tangent frames both renderers use (core/tangents.h), for bumped materials only.
        if (material.surface.bump.source != BumpSource::None) {
            auto& cached = tangents[prepared.mesh.get()];
            if (!cached)
                cached =
                    std::make_shared<const std::vector<glm::vec4>>(meshTangents(*prepared.mesh));
            prepared.tangents = cached;
        }
        tracer.objects_.push_back(prepared);
        if (prepared.exact != MeshShape::Triangles) {  // no triangles: intersected exactly
            tracer.exactObjects_.push_back(uint32_t(o));
            continue;
        }

        const Mesh& mesh = *prepared.mesh;
        std::vector<glm::dvec3> world(mesh.positions.size());
        for (size_t i = 0; i < world.size(); ++i)
            world[i] = glm::dvec3(object.model * glm::dvec4(glm::dvec3(mesh.positions[i]), 1.0));
        for (size_t t = 0; t < mesh.triangleCount(); ++t) {
            BvhTriangle tri;
            tri.v0 = world[mesh.indices[3 * t]];
            tri.v1 = world[mesh.indices[3 * t + 1]];
            tri.v2 = world[mesh.indices[3 * t + 2]];
            tri.object = uint32_t(o);
            tri.triangle = uint32_t(t);
            triangles.push_back(tri);
        }
    }
    tracer.openEdges_ = openEdgeMasks(triangles, scene.objects.size());
    tracer.bvh_ = std::make_shared<const Bvh>(std::move(triangles));
    tracer.materialContext_ = materialContext;
    tracer.bumpTextures_ = bumpTextures;
    return tracer;
}

glm::dvec3 Tracer::rayDirection(double px, double py, int width, int height) const {
    const double aspect = double(width) / double(height);
    const double ndcX = 2.0 * px / width - 1.0;
    const double ndcY = 1.0 - 2.0 * py / height;
    return forward_ + (ndcX * tanHalfFovY_ * aspect) * right_ + (ndcY * tanHalfFovY_) * up_;
}

RayDifferential Tracer::rayDifferential(double px, double py, int width, int height,
                                        int samplesPerAxis) const {
    const double step = 1.0 / samplesPerAxis;
    return {rayDirection(px + step, py, width, height), rayDirection(px, py + step, width, height)};
}

Sample Tracer::trace(double px, double py, int width, int height, int samplesPerAxis) const {
    const RayDifferential differential = rayDifferential(px, py, width, height, samplesPerAxis);
    return traceDirection(rayDirection(px, py, width, height), &differential);
}

Sample Tracer::traceBehind(double px, double py, int width, int height, int samplesPerAxis,
                           double depth) const {
    const RayDifferential differential = rayDifferential(px, py, width, height, samplesPerAxis);
    return shade(rayDirection(px, py, width, height), &differential, nullptr, depth * (1.0 + 1e-9));
}

glm::dvec3 Tracer::background(const glm::dvec3& direction) const {
    if (!environmentImage_) return environment_.color;
    // The skybox: a scene that reflects draws its background from the cube, at level 0.
    // (A cube of the surroundings holds the scene's objects: no skybox from it.)
    if (environmentCube_ && environment_.cube.source == CubeSource::Panorama)
        return environment_.intensity *
               glm::dvec3(sampleLod(*environmentCube_, cubeSampler(), direction, 0.0));
    const glm::dvec2 uv = latLongCoordinates(direction);
    return environment_.intensity * sampleLatLong(*environmentImage_, uv.x, uv.y);
}

namespace {

// The world-space point where the ray o + t d meets the plane through `point` with normal `n`,
// minus `point`; infinite when the ray is parallel to the plane or meets it at t <= 0 (behind the
// camera): then no finite footprint exists, and an infinite one fades every octave out, as the
// GPU's huge derivatives at a grazing silhouette do.
glm::dvec3 planeOffset(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& point,
                       const glm::dvec3& n) {
    const double denominator = glm::dot(n, d);
    const double t = glm::dot(n, point - o) / denominator;
    if (!(t > 0.0) || !std::isfinite(t)) return glm::dvec3(std::numeric_limits<double>::infinity());
    return o + t * d - point;
}

}  // namespace

Sample Tracer::traceWithFootprint(const glm::dvec3& direction, double objectFootprint) const {
    return shade(direction, nullptr, &objectFootprint);
}

Sample Tracer::traceDirection(const glm::dvec3& direction,
                              const RayDifferential* differential) const {
    return shade(direction, differential, nullptr);
}

std::optional<std::pair<double, double>> Tracer::footprintInterval(double px, double py, int width,
                                                                   int height, int k) const {
    const glm::dvec3 centre = rayDirection(px, py, width, height);
    const std::optional<RayHit> hit = closestHit(centre, camera_.nearPlane);
    if (!hit) return std::nullopt;
    const Object& object = objects_[hit->object];
    const Mesh& mesh = hitMesh(*hit);
    const uint32_t* index = &mesh.indices[3 * size_t(hit->triangle)];
    const glm::dmat3 linear(object.model);
    const glm::dvec3 p0 = glm::dvec3(mesh.positions[index[0]]),
                     p1 = glm::dvec3(mesh.positions[index[1]]),
                     p2 = glm::dvec3(mesh.positions[index[2]]);
    const glm::dvec3 normal = glm::cross(linear * (p1 - p0), linear * (p2 - p0));
    const glm::dvec3 world = camera_.position + hit->t * centre;
    const double step = 1.0 / k;
    // The point of the triangle's plane seen at sample offset (i, j) (in sample steps).
    auto at = [&](int i, int j) {
        return world + planeOffset(camera_.position,
                                   rayDirection(px + i * step, py + j * step, width, height), world,
                                   normal);
    };
    auto length = [&](const glm::dvec3& a, const glm::dvec3& b) {
        const glm::dvec3 d = object.inverseLinear * (a - b);
        return isFinite(d) ? glm::length(d) : std::numeric_limits<double>::infinity();
    };
    double lowX = std::numeric_limits<double>::infinity(), highX = 0, lowY = lowX, highY = 0;
    for (int o = -1; o <= 1; ++o) {
        for (int f = -1; f <= 0; ++f) {  // backward (f = -1) or forward (f = 0) difference
            const double dx = length(at(f + 1, o), at(f, o)), dy = length(at(o, f + 1), at(o, f));
            lowX = std::min(lowX, dx);
            highX = std::max(highX, dx);
            lowY = std::min(lowY, dy);
            highY = std::max(highY, dy);
        }
    }
    return std::make_pair(std::max(lowX, lowY), std::max(highX, highY));
}

Sample Tracer::shade(const glm::dvec3& direction, const RayDifferential* differential,
                     const double* objectFootprint, double tMin) const {
    Sample sample;
    const std::optional<RayHit> hit = closestHit(direction, tMin < 0.0 ? camera_.nearPlane : tMin);
    if (!hit) {
        sample.color = background(direction);
        return sample;
    }
    const Object& object = objects_[hit->object];
    const Mesh& mesh = hitMesh(*hit);
    const MaterialDesc& material = materials_[object.material];
    const uint32_t* index = &mesh.indices[3 * size_t(hit->triangle)];
    // The slide's barycentric form: with beta and gamma the weights of the second and third
    // corner, every attribute is f(beta, gamma) = f_a + beta (f_b - f_a) + gamma (f_c - f_a).
    const glm::dvec3 b = hit->barycentric;
    const double beta = b.y, gamma = b.z;
    auto interpolate = [&](const auto& fa, const auto& fb, const auto& fc) {
        return fa + beta * (fb - fa) + gamma * (fc - fa);
    };

    sample.hit = true;
    sample.depth = hit->t;
    sample.object = hit->object;
    sample.triangle = hit->triangle;
    sample.objectPoint =
        interpolate(glm::dvec3(mesh.positions[index[0]]), glm::dvec3(mesh.positions[index[1]]),
                    glm::dvec3(mesh.positions[index[2]]));
    sample.worldPoint = glm::dvec3(object.model * glm::dvec4(sample.objectPoint, 1.0));
    // Interpolate, transform by the normal matrix, then normalise once. (A zero interpolated
    // normal would leave only the ambient term.)
    const glm::dvec3 n = object.normalMatrix * interpolate(glm::dvec3(mesh.normals[index[0]]),
                                                           glm::dvec3(mesh.normals[index[1]]),
                                                           glm::dvec3(mesh.normals[index[2]]));
    const double length = glm::length(n);
    sample.normal = length > 0.0 ? n / length : glm::dvec3(0.0);

    if (differential) {
        // Ray differentials against the plane of the hit triangle (not the mesh), mapped to
        // object space by the inverse of the model's linear part (an offset has no translation).
        const glm::dvec3 p0 = glm::dvec3(mesh.positions[index[0]]),
                         p1 = glm::dvec3(mesh.positions[index[1]]),
                         p2 = glm::dvec3(mesh.positions[index[2]]);
        const glm::dmat3 linear(object.model);
        const glm::dvec3 plane = glm::cross(linear * (p1 - p0), linear * (p2 - p0));
        const glm::dvec3 ox =
            planeOffset(camera_.position, differential->dx, sample.worldPoint, plane);
        const glm::dvec3 oy =
            planeOffset(camera_.position, differential->dy, sample.worldPoint, plane);
        sample.dPdx = isFinite(ox) ? object.inverseLinear * ox : ox;
        sample.dPdy = isFinite(oy) ? object.inverseLinear * oy : oy;
    }
    if (objectFootprint) {
        sample.dPdx = glm::dvec3(*objectFootprint, 0.0, 0.0);
        sample.dPdy = glm::dvec3(0.0);
    }
    // Mesh UV and its differentials: barycentric interpolation at the hit, and at the
    // differential rays' points on the triangle's plane (UV is affine in the plane).
    const glm::dvec2 uv0(mesh.uvs[index[0]]), uv1(mesh.uvs[index[1]]), uv2(mesh.uvs[index[2]]);
    sample.uv = interpolate(uv0, uv1, uv2);
    glm::dvec2 dUVdx(0.0), dUVdy(0.0);
    if (differential && !objectFootprint) {
        // Object-space offsets, so the triangle's own (object-space) edges serve.
        const glm::dvec3 e1 =
            glm::dvec3(mesh.positions[index[1]]) - glm::dvec3(mesh.positions[index[0]]);
        const glm::dvec3 e2 =
            glm::dvec3(mesh.positions[index[2]]) - glm::dvec3(mesh.positions[index[0]]);
        const double d11 = glm::dot(e1, e1), d12 = glm::dot(e1, e2), d22 = glm::dot(e2, e2);
        const double denominator = d11 * d22 - d12 * d12;
        auto uvChange = [&](const glm::dvec3& offset) {
            if (!isFinite(offset) || denominator == 0.0)
                return glm::dvec2(std::numeric_limits<double>::infinity());
            const double a = glm::dot(offset, e1), c = glm::dot(offset, e2);
            const double beta = (d22 * a - d12 * c) / denominator,
                         gamma = (d11 * c - d12 * a) / denominator;
            return beta * (uv1 - uv0) + gamma * (uv2 - uv0);
        };
        dUVdx = uvChange(sample.dPdx);
        dUVdy = uvChange(sample.dPdy);
    }
    sample.dUVdx = dUVdx;
    sample.dUVdy = dUVdy;
    SurfaceHit surface{sample.objectPoint, sample.dPdx,  sample.dPdy,
                       sample.uv,          sample.dUVdx, sample.dUVdy};
    surface.normal = sample.normal;
    surface.viewDirection = glm::normalize(-direction);
    {
        const glm::dmat3 linear(object.model);
        const glm::dvec3 plane = glm::cross(
            linear * (glm::dvec3(mesh.positions[index[1]]) - glm::dvec3(mesh.positions[index[0]])),
            linear * (glm::dvec3(mesh.positions[index[2]]) - glm::dvec3(mesh.positions[index[0]])));
        const double planeLength = glm::length(plane);
        if (planeLength > 0.0) {
            const glm::dvec3 g = plane / planeLength;
            surface.geometricNormal = glm::dot(g, surface.viewDirection) < 0.0 ? -g : g;
        }
    }
    const MaterialValue value =
        evaluateMaterial(material, surface, materialContext_->inputs(object.material));
    sample.albedo = value.albedo;
    // Bump mapping changes the shading normal only (reference/bump.h); then the lighting
    // (reference/lighting.h), per sample (Phong) or per vertex and interpolated (Gouraud).
    sample.normal = bumpedShadingNormal(object, *hit, surface, value.normal);
    const LightingTerms terms = shadingTerms(object, *hit, sample, surface.viewDirection);
    sample.irradiance = terms.diffuse;
    sample.specular = terms.specular;
    sample.color = sample.albedo * terms.diffuse + terms.specular;
    // Environment mapping (core/surface_options.h): colour = (1 - k) lit + k E(R).
    const SurfaceOptions& options = materials_[object.material].surface;
    if (options.reflectance > 0.0 && environmentCube_) {
        sample.reflectance = options.reflectance;
        sample.reflected =
            reflectionDirection(surface.viewDirection, sample.normal, surface.geometricNormal);
        sample.reflectionLod = options.roughness * double(environmentCube_->levels.size() - 1);
        sample.environment =
            environment_.intensity * glm::dvec3(sampleLod(*environmentCube_, cubeSampler(),
                                                          sample.reflected, sample.reflectionLod));
        sample.color =
            (1.0 - sample.reflectance) * sample.color + sample.reflectance * sample.environment;
    }
    // A bumped normal that fell back to the triangle's plane (a zero perturbed normal,
    // reference/bump.h) is constant per triangle: the triangle's edges are then shading
    // discontinuities, as a crease's are, and the GPU's pixel may fall on either side.
    const bool faceted =
        materials_[object.material].surface.bump.source != BumpSource::None &&
        (sample.normal == surface.geometricNormal || sample.normal == -surface.geometricNormal);
    const uint32_t group = faceted ? 0x80000000u | hit->triangle : mesh.groups[hit->triangle];
    sample.region = hitRegion(hit->object, group, value.region);
    return sample;
}

glm::dvec3 Tracer::bumpedShadingNormal(const Object& object, const RayHit& hit,
                                       const SurfaceHit& surface, const glm::dvec3& normal) const {
    const BumpOptions& bump = materials_[object.material].surface.bump;
    if (bump.source == BumpSource::None || !object.tangents) return normal;
    // An exact shape's frame is its tangent triangle's (exact_shapes.h): Lengyel's rule
    // (core/tangents.h) on its linear UV map gives dp/du of the parametrisation at the hit.
    const Mesh& mesh = hitMesh(hit);
    const std::vector<glm::vec4> exactFrames =
        object.exact != MeshShape::Triangles ? computeTangents(mesh) : std::vector<glm::vec4>();
    const uint32_t* index = &mesh.indices[3 * size_t(hit.triangle)];
    const glm::dvec3 b = hit.barycentric;
    const std::vector<glm::vec4>& t =
        object.exact != MeshShape::Triangles ? exactFrames : *object.tangents;
    // The tangent is a direction in the surface: it moves with the model's linear part (not the
    // normal matrix); a mirroring model flips the frame's handedness.
    const glm::dvec4 tangent = b.x * glm::dvec4(t[index[0]]) + b.y * glm::dvec4(t[index[1]]) +
                               b.z * glm::dvec4(t[index[2]]);
    const glm::dmat3 linear(object.model);
    const double mirror = glm::determinant(linear) < 0.0 ? -1.0 : 1.0;
    const BumpFrame frame = bumpFrame(normal, linear * glm::dvec3(tangent), mirror * tangent.w,
                                      surface.geometricNormal);
    BumpInputs in;
    in.texture = bumpTextures_->textures[object.material].get();
    in.noise = materialContext_->noise.get();
    in.uv = surface.uv;
    in.objectPoint = surface.objectPoint;
    in.normalMatrix = object.normalMatrix;
    return bumpedNormal(bump, frame, in);
}

LightingTerms Tracer::shadingTerms(const Object& object, const RayHit& hit, const Sample& sample,
                                   const glm::dvec3& toEye) const {
    const SurfaceOptions& options = materials_[object.material].surface;
    if (options.shading == ShadingRate::PerFragment)
        return lightingTerms(options, lights_, ambient_, sample.worldPoint, sample.normal, toEye);
    // Gouraud: the terms at each corner from its own normal (normalised after the normal
    // matrix, as the vertex stage does) and position, blended barycentrically.
    const Mesh& mesh = *object.mesh;
    const uint32_t* index = &mesh.indices[3 * size_t(hit.triangle)];
    LightingTerms corner[3];
    for (int k = 0; k < 3; ++k) {
        const glm::dvec3 p =
            glm::dvec3(object.model * glm::dvec4(glm::dvec3(mesh.positions[index[k]]), 1.0));
        const glm::dvec3 n = object.normalMatrix * glm::dvec3(mesh.normals[index[k]]);
        const double length = glm::length(n);
        const glm::dvec3 v = camera_.position - p;
        const double distance = glm::length(v);
        corner[k] = lightingTerms(options, lights_, ambient_, p,
                                  length > 0.0 ? n / length : glm::dvec3(0.0),
                                  distance > 0.0 ? v / distance : glm::dvec3(0.0));
    }
    return interpolateTerms(corner, hit.barycentric);
}

namespace {

// Frame::lower/upper: at pixels whose 3x3 neighbourhood holds more than one region id, the
// per-channel extremes over each sample, the 8 points at +-delta around it (delta in the sample
// grid's own pixels, so the bound follows the GPU's k-times larger render) and one point inside
// each triangle that meets the square of half-size delta around it (Tracer::coveringPositions:
// the triangles the rasterizer's vertex snapping lets cover the sample), averaged over the k*k
// samples as the pixel value is; elsewhere the pixel value itself.
// `frame` holds image rows [firstRow, firstRow + frame.height) of an image `height` rows high,
// with lower/upper set to rgba; the bounds are made for its rows [begin, end), whose neighbouring
// rows it holds too (where the image has them).
void addBounds(const Tracer& tracer, const Options& options, Frame& frame, int firstRow, int height,
               int begin, int end, int threads) {
    const int width = frame.width, k = options.samplesPerAxis;
    const double delta = options.positionTolerance / k;
    const std::vector<glm::dvec2> samples =
        pixelSampleOffsets(k, options.samplePhase, options.mirroredPhase);
    auto boundRow = [&](int row) {
        const int local = begin + row, y = firstRow + local;  // the frame's row, the image's
        for (int x = 0; x < width; ++x) {
            const uint32_t id = frame.region[size_t(local) * width + x];
            bool discontinuity = false;
            for (int ny = std::max(0, y - 1); ny <= std::min(height - 1, y + 1); ++ny)
                for (int nx = std::max(0, x - 1); nx <= std::min(width - 1, x + 1); ++nx) {
                    const uint32_t n = frame.region[size_t(ny - firstRow) * width + nx];
                    discontinuity = discontinuity || n != id || n == kMixedRegion;
                }
            if (!discontinuity) continue;
            glm::dvec3 lowSum(0.0), highSum(0.0);
            for (const glm::dvec2& offset : samples) {
                glm::dvec3 low(std::numeric_limits<double>::infinity()), high(-low);
                const double sx = x + offset.x, sy = y + offset.y;
                const auto add = [&](const glm::dvec3& c) {
                    low = glm::min(low, c);
                    high = glm::max(high, c);
                };
                const auto include = [&](double px, double py) {
                    const Sample s = tracer.trace(px, py, width, height, k);
                    add(s.color);
                    // A crack along an open edge of the hit's triangle: what lies behind.
                    if (s.hit &&
                        tracer.openEdgeNear(s.object, s.triangle, sx, sy, width, height, delta))
                        add(tracer.traceBehind(px, py, width, height, k, s.depth).color);
                };
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) include(sx + dx * delta, sy + dy * delta);
                // Every triangle that may cover the sample within delta (a sliver may pass
                // between the 9 points): a ray inside its part of the square.
                for (const glm::dvec2& q : tracer.coveringPositions(sx, sy, width, height, delta))
                    include(q.x, q.y);
                lowSum += low;
                highSum += high;
            }
            const size_t p = size_t(local) * width + x;
            frame.lower[p] = glm::vec4(glm::vec3(lowSum / double(k * k)), 1.0f);
            frame.upper[p] = glm::vec4(glm::vec3(highSum / double(k * k)), 1.0f);
            if (frame.lower[p] != frame.upper[p]) frame.boundRules[p] |= kRulePosition;
        }
    };
    parallelFor(end - begin, threads, boundRow);
}

// What the GPU may legitimately show at a sample beyond its exact value: the colour range over
// the inputs whose precision the spec leaves open. Each rule widens [low, high] for one sample.
class SampleBounds {
  public:
    SampleBounds(const Tracer& tracer, const Scene& scene, const Options& options)
        : tracer_(tracer), scene_(scene), options_(options) {
        for (const SceneObject& o : scene.objects) {
            const MaterialDesc& m = scene.materials[o.material];
            noise_ = noise_ || findMaterialEvaluator(m.kind)->usesNoise;
            textures_ = textures_ || findMaterialEvaluator(m.kind)->lookup != nullptr;
        }
        texturePrecision_.subTexelBits = options.subTexelPrecisionBits;
        texturePrecision_.mipmapBits = options.mipmapPrecisionBits;
        texturePrecision_.colorThreshold = glm::dvec4(0.0);
        if (!scene.environment.image.empty() && options.environment) {
            background_ = true;
            environment_.kind = Texture::Kind::Image2D;
            TextureLevel level;
            level.width = options.environment->width;
            level.height = options.environment->height;
            for (const glm::vec4& t : options.environment->rgba)
                level.texels.push_back(glm::dvec4(t));
            environment_.levels.push_back(std::move(level));
            environmentSampler_.mipmapMode = MipmapMode::None;
            environmentSampler_.wrapU = Wrap::Repeat;
            environmentSampler_.wrapV = Wrap::ClampToEdge;
            backgroundPrecision_ = texturePrecision_;
            backgroundPrecision_.absoluteCoordError = std::ldexp(1.0, -11);
            // The GPU's cube holds, per texel, a lookup of the panorama with the background's
            // precision (the conversion pass computes the same atan/acos): its legal texels lie
            // between these two cubes (environment_cube.h).
            if (tracer.environmentCube() && scene.environment.cube.source == CubeSource::Panorama) {
                reflects_ = skybox_ = true;
                cubeBounds_ =
                    cubeBoundsFromPanorama(*options.environment, scene.environment.cube.size,
                                           backgroundPrecision_, options.threads);
                // The cube lookup's direction: the CTS's cube precision (10 bits a coordinate,
                // vktTextureFilteringTests), which covers the float direction's rounding (about
                // 1e-6) and the normal's change under the rasterizer's vertex snapping (2^-8
                // pixel: about 2e-4 rad on a sphere 50 pixels wide).
                cubePrecision_ = texturePrecision_;
                cubePrecision_.coordBits = 10;
                // The skybox's direction comes from the camera basis in float only (a few ulps,
                // well inside 20 bits: LookupPrecision's default, the CTS's for 2D lookups).
                skyboxPrecision_ = texturePrecision_;
            }
        }
    }

    bool needed() const { return noise_ || textures_ || background_ || reflects_; }

    // A cube of the surroundings: the GPU's faces are frames held to the reference's bounds, so
    // its texels lie between the faces' lower and upper frames (environment_cube.h).
    void addSurroundings(const Scene& scene, const Options& options) {
        if (!tracer_.environmentCube() || scene.environment.cube.source != CubeSource::Surroundings)
            return;
        auto cube = cubeFromSurroundings(scene, options);
        if (!cube) return;  // Tracer::create made the same faces without error
        reflects_ = true;
        cubeBounds_ = std::move(cube->bounds);
        cubePrecision_ = texturePrecision_;
        cubePrecision_.coordBits = 10;  // as for the panorama's cube (above)
    }

    // Returns the BoundRule bits of the rules that widened [low, high] beyond the sample.
    uint8_t widen(double px, double py, int width, int height, glm::dvec3& low,
                  glm::dvec3& high) const {
        const int k = options_.samplesPerAxis;
        const Sample centre = tracer_.trace(px, py, width, height, k);
        low = high = centre.color;
        uint8_t rules = 0;
        auto apply = [&](uint8_t rule, auto&& widenBy) {
            const glm::dvec3 l = low, h = high;
            widenBy();
            if (l != low || h != high) rules |= rule;
        };
        if (!centre.hit) {
            if (background_)
                apply(kRuleBackground, [&] { widenBackground(px, py, width, height, low, high); });
            return rules;
        }
        // Ray differentials leave no interval of footprints (FootprintRule).
        if (noise_ && options_.footprint == FootprintRule::FiniteDifferences)
            apply(kRuleFootprint, [&] { widenFootprint(px, py, width, height, low, high); });
        // The texture's and the reflection's lookups together: colour = (1 - k) (albedo D + S) +
        // k E, each lookup over its legal range (both are texture lookups: kRuleTexture).
        if (textures_ || (reflects_ && centre.reflectance > 0.0))
            apply(kRuleTexture, [&] { widenSurface(px, py, width, height, centre, low, high); });
        return rules;
    }

  private:
    // Where a noise material's octave clamp is active, the colour depends on the footprint, which
    // the GPU takes from finite differences (Tracer::footprintInterval): the colour at 9
    // footprints spread geometrically over that interval.
    void widenFootprint(double px, double py, int width, int height, glm::dvec3& low,
                        glm::dvec3& high) const {
        const auto interval =
            tracer_.footprintInterval(px, py, width, height, options_.samplesPerAxis);
        if (!interval || !(interval->first < interval->second)) return;
        const glm::dvec3 direction = tracer_.rayDirection(px, py, width, height);
        const double a = std::max(interval->first, 1e-12);
        const double b = std::min(interval->second, 1e12);
        auto include = [&](double fp) {
            const glm::dvec3 c = tracer_.traceWithFootprint(direction, fp).color;
            low = glm::min(low, c);
            high = glm::max(high, c);
        };
        for (int s = 0; s <= 8; ++s) include(a * std::pow(b / a, s / 8.0));
        if (!std::isfinite(interval->second)) include(interval->second);
    }

    // Textured materials: the GPU's LOD comes from finite-difference derivatives (per 2x2 quad on
    // lavapipe), so, as the CTS does, the LOD interval is the union of the spec's interval over
    // the sample and its 8 neighbours on the same material, widened by 2^-mipmapPrecisionBits; the
    // legal texel values over it (sub-texel precision included, lookup_verifier.h legalRange)
    // times the sample's irradiance. Anisotropic materials are implementation-defined and are
    // only checked differentially (tests/anisotropy_test.cpp), so they get the hull over a LOD
    // interval reaching down by log2(maxAnisotropy).
    void widenSurface(double px, double py, int width, int height, const Sample& centre,
                      glm::dvec3& low, glm::dvec3& high) const {
        glm::dvec3 litLow = centre.albedo * centre.irradiance + centre.specular, litHigh = litLow;
        if (textures_) textureRange(px, py, width, height, centre, litLow, litHigh);
        glm::dvec3 environmentLow = centre.environment, environmentHigh = centre.environment;
        if (reflects_ && centre.reflectance > 0.0) {
            const auto range = cubeLookupRange(
                cubeBounds_, centre.reflected,
                widenLodRange({centre.reflectionLod, centre.reflectionLod}, cubePrecision_),
                cubePrecision_);
            environmentLow = scene_.environment.intensity * range.first;
            environmentHigh = scene_.environment.intensity * range.second;
        }
        const double k = centre.reflectance;
        low = glm::min(low, (1.0 - k) * litLow + k * environmentLow);
        high = glm::max(high, (1.0 - k) * litHigh + k * environmentHigh);
    }

    // The lit colour's range over the texture's legal lookups (albedo * D + S; unchanged where
    // the material has no texture lookup).
    void textureRange(double px, double py, int width, int height, const Sample& centre,
                      glm::dvec3& low, glm::dvec3& high) const {
        const size_t material = scene_.objects[centre.object].material;
        const MaterialDesc& m = scene_.materials[material];
        const MaterialInputs inputs = tracer_.materialContext().inputs(material);
        const Texture* texture = inputs.texture;
        if (!texture || !findMaterialEvaluator(m.kind)->lookup) return;
        const int k = options_.samplesPerAxis;
        const SamplerState s = *inputs.sampler;
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        // Ray differentials: the sample's own derivatives only (FootprintRule).
        const int reach = options_.footprint == FootprintRule::FiniteDifferences ? 1 : 0;
        for (int dy = -reach; dy <= reach; ++dy)
            for (int dx = -reach; dx <= reach; ++dx) {
                const Sample n =
                    tracer_.trace(px + double(dx) / k, py + double(dy) / k, width, height, k);
                if (!n.hit || scene_.objects[n.object].material != material) continue;
                const TextureLookup l = materialTextureLookup(
                    m, SurfaceHit{n.objectPoint, n.dPdx, n.dPdy, n.uv, n.dUVdx, n.dUVdy}, inputs);
                const auto interval = lodInterval(*texture, s, l.dx, l.dy);
                lo = std::min(lo, interval.first);
                hi = std::max(hi, interval.second);
            }
        if (inputs.anisotropy > 1) lo -= std::log2(double(inputs.anisotropy));
        const TextureLookup l =
            materialTextureLookup(m,
                                  SurfaceHit{centre.objectPoint, centre.dPdx, centre.dPdy,
                                             centre.uv, centre.dUVdx, centre.dUVdy},
                                  inputs);
        LookupPrecision precision = texturePrecision_;
        precision.absoluteCoordError = materialCoordinateError(m);
        const auto range =
            legalRange(*texture, s, l.coord, widenLodRange({lo, hi}, precision), precision);
        // The albedo's range: the texel's times the material's factor (glTF's baseColorFactor),
        // per channel at both ends (a factor below 0 would swap them).
        const glm::dvec3 scale = materialTexelScale(m);
        const glm::dvec3 albedoA = scale * glm::dvec3(range.first);
        const glm::dvec3 albedoB = scale * glm::dvec3(range.second);
        low = glm::min(low, glm::min(albedoA, albedoB) * centre.irradiance + centre.specular);
        high = glm::max(high, glm::max(albedoA, albedoB) * centre.irradiance + centre.specular);
    }

    // The environment image seen in the background: the GPU computes the direction in float and
    // its atan/acos have an error of up to 4096 ULP (Vulkan's SPIR-V precision appendix; about
    // 1e-3 rad near pi, 1.6e-4 in u), and its bilinear weights have subTexelPrecisionBits. So a
    // background pixel may show any legal bilinear value (legalRange) at a coordinate within 2^-11
    // of the reference's in u and v (LookupPrecision::absoluteCoordError), times the intensity.
    void widenBackground(double px, double py, int width, int height, glm::dvec3& low,
                         glm::dvec3& high) const {
        if (skybox_) {  // the skybox: the cube at level 0
            const auto range =
                cubeLookupRange(cubeBounds_, tracer_.rayDirection(px, py, width, height),
                                widenLodRange({0.0, 0.0}, skyboxPrecision_), skyboxPrecision_);
            low = glm::min(low, scene_.environment.intensity * range.first);
            high = glm::max(high, scene_.environment.intensity * range.second);
            return;
        }
        const glm::dvec2 uv = latLongCoordinates(tracer_.rayDirection(px, py, width, height));
        const auto range = legalRange(environment_, environmentSampler_, glm::dvec3(uv, 0.0),
                                      {0.0, 0.0}, backgroundPrecision_);
        low = glm::min(low, scene_.environment.intensity * glm::dvec3(range.first));
        high = glm::max(high, scene_.environment.intensity * glm::dvec3(range.second));
    }

    const Tracer& tracer_;
    const Scene& scene_;
    const Options& options_;
    bool noise_ = false, textures_ = false, background_ = false, reflects_ = false, skybox_ = false;
    LookupPrecision texturePrecision_, backgroundPrecision_, cubePrecision_, skyboxPrecision_;
    CubeBounds cubeBounds_;
    Texture environment_;
    SamplerState environmentSampler_;
};

// Widens lower/upper of the frame's rows [begin, end) by SampleBounds, averaged over the k*k
// samples like the pixel value, in one pass (each sample traced once for all the rules); `frame`
// as for addBounds.
void addSampleBounds(const SampleBounds& bounds, const Options& options, Frame& frame, int firstRow,
                     int height, int begin, int end, int threads) {
    const int width = frame.width, k = options.samplesPerAxis;
    const std::vector<glm::dvec2> samples =
        pixelSampleOffsets(k, options.samplePhase, options.mirroredPhase);
    auto boundRow = [&](int row) {
        const int local = begin + row, y = firstRow + local;
        for (int x = 0; x < width; ++x) {
            glm::dvec3 lowSum(0.0), highSum(0.0);
            bool widened = false;
            uint8_t rules = 0;
            for (const glm::dvec2& offset : samples) {
                glm::dvec3 low, high;
                rules |= bounds.widen(x + offset.x, y + offset.y, width, height, low, high);
                widened = widened || low != high;
                lowSum += low;
                highSum += high;
            }
            if (!widened) continue;
            const size_t p = size_t(local) * width + x;
            frame.boundRules[p] |= rules;
            for (int c = 0; c < 3; ++c) {
                frame.lower[p][c] = std::min(frame.lower[p][c], float(lowSum[c] / double(k * k)));
                frame.upper[p][c] = std::max(frame.upper[p][c], float(highSum[c] / double(k * k)));
            }
        }
    };
    parallelFor(end - begin, threads, boundRow);
}

// The frame's colour, coverage and region ids for image rows [firstRow, firstRow + frame.height)
// of an image `height` rows high. Each pixel depends only on its own samples, summed in a fixed
// order, so the split of rows across threads (or into bands) cannot change any bit of the result.
void renderRows(const Tracer& tracer, const Options& options, Frame& frame, int firstRow,
                int height, int threads) {
    const int width = frame.width, k = options.samplesPerAxis;
    const std::vector<glm::dvec2> samples =
        pixelSampleOffsets(k, options.samplePhase, options.mirroredPhase);
    auto renderRow = [&](int local) {
        const int y = firstRow + local;
        for (int x = 0; x < width; ++x) {
            glm::dvec3 sum(0.0);
            int hits = 0;  // alpha: the fraction of the samples that see a surface (coverage)
            uint32_t region = kBackgroundRegion;
            for (size_t n = 0; n < samples.size(); ++n) {
                const double px = x + samples[n].x, py = y + samples[n].y;
                const Sample s = tracer.trace(px, py, width, height, k);
                sum += s.color;
                hits += s.hit ? 1 : 0;
                if (n == 0)
                    region = s.region;
                else if (s.region != region)
                    region = kMixedRegion;
            }
            frame.at(x, local) =
                glm::vec4(glm::vec3(sum / double(k * k)), float(hits) / float(k * k));
            frame.region[size_t(local) * width + x] = region;
        }
    };
    parallelFor(frame.height, threads, renderRow);
}

// Drops `above` rows from the top and `below` from the bottom of every per-pixel vector, in
// place (no second copy of the band).
void dropRows(Frame& frame, int above, int below) {
    const size_t begin = size_t(above) * frame.width;
    const size_t end = size_t(frame.height - below) * frame.width;
    auto crop = [&](auto& v) {
        if (v.empty()) return;
        v.erase(v.begin() + end, v.end());
        v.erase(v.begin(), v.begin() + begin);
    };
    crop(frame.rgba);
    crop(frame.region);
    crop(frame.lower);
    crop(frame.upper);
    crop(frame.boundRules);
    frame.height -= above + below;
}

}  // namespace

std::vector<glm::dvec2> pixelSampleOffsets(int samplesPerAxis, double samplePhase,
                                           bool mirroredPhase) {
    const int k = samplesPerAxis;
    auto at = [&](int i) {
        const double phase = mirroredPhase && 2 * i >= k ? 1.0 - samplePhase : samplePhase;
        return (i + phase) / k;
    };
    std::vector<glm::dvec2> offsets;
    offsets.reserve(size_t(k) * size_t(k));
    for (int j = 0; j < k; ++j)
        for (int i = 0; i < k; ++i) offsets.emplace_back(at(i), at(j));
    return offsets;
}

Status renderBands(const Scene& scene, const Options& options, int bandRows, const BandSink& sink) {
    if (options.width <= 0 || options.height <= 0)
        return makeError("reference: image size must be positive, got " +
                         std::to_string(options.width) + "x" + std::to_string(options.height));
    if (options.samplesPerAxis < 1 || options.samplesPerAxis > 64)
        return makeError("reference: samplesPerAxis must be in [1, 64]");
    if (!(options.samplePhase >= 0.0 && options.samplePhase < 1.0))
        return makeError("reference: samplePhase must be in [0, 1)");
    if (options.mirroredPhase && options.samplesPerAxis % 2 != 0)
        return makeError("reference: a mirrored phase needs an even samplesPerAxis");
    if (options.threads < 0) return makeError("reference: threads must be >= 0");
    if (bandRows < 1) return makeError("reference: bands must have at least one row");
    int threads = options.threads > 0 ? options.threads
                                      : int(std::max(1u, std::thread::hardware_concurrency()));
    TEXMAP_TRY_ASSIGN(const Tracer tracer,
                      Tracer::create(scene, options.environment, threads, options.exactShapes));
    // Made once for all the bands (its cubes are the costly part).
    std::optional<SampleBounds> sampleBounds;
    if (options.footprintBounds) {
        sampleBounds.emplace(tracer, scene, options);
        sampleBounds->addSurroundings(scene, options);
    }
    const bool positionBounds = options.positionTolerance > 0.0;
    const bool bounds = positionBounds || options.footprintBounds;

    const int width = options.width, height = options.height;
    for (int first = 0; first < height; first += bandRows) {
        const int last = std::min(height, first + bandRows);
        // The position bounds read the region ids of the rows above and below.
        const int above = positionBounds && first > 0 ? 1 : 0;
        const int below = positionBounds && last < height ? 1 : 0;
        Frame band(width, last - first + above + below);
        band.region.assign(band.rgba.size(), kBackgroundRegion);
        const int bandThreads = std::min(threads, band.height);
        renderRows(tracer, options, band, first - above, height, bandThreads);
        if (bounds) {
            band.lower = band.rgba;
            band.upper = band.rgba;
            band.boundRules.assign(band.rgba.size(), 0);
        }
        const int begin = above, end = band.height - below;
        if (positionBounds)
            addBounds(tracer, options, band, first - above, height, begin, end, bandThreads);
        if (sampleBounds && sampleBounds->needed())
            addSampleBounds(*sampleBounds, options, band, first - above, height, begin, end,
                            bandThreads);
        dropRows(band, above, below);
        TEXMAP_TRY(sink(first, band));
    }
    return Ok{};
}

Result<Frame> render(const Scene& scene, const Options& options) {
    Frame frame;
    TEXMAP_TRY(renderBands(scene, options, std::max(options.height, 1), [&](int, Frame& band) {
        frame = std::move(band);
        return Status(Ok{});
    }));
    return frame;
}

}  // namespace texmap::reference
