#include "feature_table.h"

#include "compute_output.h"
#include "displacement.h"
#include "environment.h"
#include "environment_cube.h"
#include "material_textures.h"
#include "meshes.h"
#include "noise_bake.h"
#include "noise_tables.h"
#include "ray_cast.h"
#include "surfaces.h"
#include "wavefront_shade.h"

namespace texmap {

namespace {

std::string rasterOnly(const Scene&, const SceneFeatures&) {
    return "raster path only (the compute path reads its geometry from the ray-cast buffers)";
}
std::string computeOnly(const Scene&, const SceneFeatures&) {
    return "compute path only (--path compute)";
}

const FeatureInfo kMeshesOnComputePath = {kMeshesFeature.name, kMeshesFeature.builds, rasterOnly,
                                          nullptr};
const FeatureInfo kRayCastOnRasterPath = {kRayCastFeature.name, kRayCastFeature.builds, computeOnly,
                                          nullptr};
const FeatureInfo kWavefrontShadeOnRasterPath = {
    kWavefrontShadeFeature.name, kWavefrontShadeFeature.builds, computeOnly, nullptr};
const FeatureInfo kDisplacementOnComputePath = {kDisplacementFeature.name,
                                                kDisplacementFeature.builds, rasterOnly, nullptr};
const FeatureInfo kComputeOutputOnRasterPath = {kComputeOutputFeature.name,
                                                kComputeOutputFeature.builds, computeOnly, nullptr};

// Each may use the products of those before it (the surfaces read the meshes, the textures and
// the baked fields; the shade passes read the ray cast's queues).
const FeatureInfo* const kRaster[] = {&kMeshesFeature,
                                      &kNoiseTablesFeature,
                                      &kMaterialTexturesFeature,
                                      &kNoiseBakeFeature,
                                      &kDisplacementFeature,
                                      &kEnvironmentFeature,
                                      &kEnvironmentCubeFeature,
                                      &kSurfacesFeature,
                                      &kRayCastOnRasterPath,
                                      &kWavefrontShadeOnRasterPath,
                                      &kComputeOutputOnRasterPath};
const FeatureInfo* const kCompute[] = {
    &kMeshesOnComputePath,    &kNoiseTablesFeature,        &kMaterialTexturesFeature,
    &kNoiseBakeFeature,       &kDisplacementOnComputePath, &kEnvironmentFeature,
    &kEnvironmentCubeFeature, &kSurfacesFeature,           &kRayCastFeature,
    &kWavefrontShadeFeature,  &kComputeOutputFeature};

}  // namespace

std::span<const FeatureInfo* const> featureTable(RenderPath path) {
    if (path == RenderPath::Compute) return kCompute;
    return kRaster;
}

}  // namespace texmap
