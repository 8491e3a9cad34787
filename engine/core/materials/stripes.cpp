// Solid stripes: s = dot(p, axis) at the object-space point p, and
//   hard:   colour = sin(pi s / width) > 0 ? color1 : color0
//   smooth: t = (1 + sin(pi s / width)) / 2, colour = (1 - t) color0 + t color1
// GPU side: shaders/materials/stripes.glsl; CPU reference: engine/reference/materials/stripes.cpp.
//
// "antialias": true (default false) replaces t by its mean over a box of width D along s, the
// pixel's footprint on the stripe axis: D = sqrt((axis . dP/dx)^2 + (axis . dP/dy)^2), the width
// of the box whose variance (D^2 / 12) is that of s over the pixel's square (the convolution of
// two boxes of widths |axis . dP/dx| and |axis . dP/dy|). In units of the period 2 width,
// u = s / (2 width), q = fract(u), and the box's half-width is h = D / (4 width).
//   hard: t is the indicator of q in (0, 1/2); its antiderivative is
//         T(u) = floor(u) / 2 + clamp(u - floor(u), 0, 1/2), so
//         mean t = (T(q + h) - T(q - h)) / (2 h), the fraction of the box that is covered.
//   smooth: (1 / D) int_{s - D/2}^{s + D/2} sin(pi x / width) dx
//         = (width / (pi D)) [cos(pi (s - D/2) / width) - cos(pi (s + D/2) / width)]
//         = sin(pi s / width) * sin(pi D / (2 width)) / (pi D / (2 width)),
//         so mean t = (1 + sin(pi s / width) sinc(2 pi h)) / 2 with sinc(x) = sin(x) / x, written
//         as its Taylor series for small x (where sin(x) / x would divide the sine's absolute
//         error by x) and with the argument reduced by whole periods otherwise.
// The mean fades to the stripes' average ((c0 + c1) / 2) as the footprint grows beyond a period,
// as the noise's octaves above Nyquist fade to theirs. Boxes narrower than 2^-20 periods (below
// float32's resolution of q) keep the point value, so a surface lying exactly on a stripe edge
// with a zero footprint shows one side as without the option.
#include "stripes.h"

#include "../scene.h"
#include "two_colors.h"

namespace texmap {

std::string_view StripesKind::name() const {
    return "stripes";
}

Result<MaterialDesc> StripesKind::parse(const JsonReader& r) const {
    TEXMAP_TRY(r.allowOnlyKeys({"kind", "axis", "width", "colors", "blend", "antialias"}));
    MaterialDesc m;
    glm::dvec3 axis(1.0, 0.0, 0.0);
    if (r.has("axis") && r.json().at("axis").is_string()) {
        std::string a;
        TEXMAP_TRY_ASSIGN(a, r.choice("axis", {"x", "y", "z"}));
        axis = a == "x"   ? glm::dvec3(1, 0, 0)
               : a == "y" ? glm::dvec3(0, 1, 0)
                          : glm::dvec3(0, 0, 1);
    } else {
        TEXMAP_TRY_ASSIGN(axis, r.vec3("axis", axis));
        if (glm::length(axis) < 1e-12) return r.errorAt("axis", "must not be zero");
        axis = glm::normalize(axis);
    }
    double width;
    TEXMAP_TRY_ASSIGN(width, r.number("width"));
    if (!(width > 0.0)) return r.errorAt("width", "must be > 0");
    TEXMAP_TRY(readTwoColors(r, m));
    TEXMAP_TRY_ASSIGN(m.options["blend"], r.choice("blend", {"hard", "smooth"}, "smooth"));
    bool antialias;
    TEXMAP_TRY_ASSIGN(antialias, r.boolean("antialias", false));
    m.options["antialias"] = antialias ? "true" : "false";
    m.vectors["axis"] = axis;
    m.scalars["width"] = width;
    return m;
}

namespace {

// The sabotage "stripes-world-space" (core/defects.h): the shader sends the object point through
// float32 world space and back, with the model matrix of the first object that uses the material
// (rows of [L | t] in vectorB, scalars, scalarsB; rows of its inverse [L^-1 | -L^-1 t] in colorC,
// bakeOrigin, bakeInvExtent), as a renderer that keeps world-space positions in float does.
void packWorldRoundTrip(gpu::MaterialParams& p, const PackInputs& in) {
    glm::dmat4 model(1.0);
    if (in.scene)
        for (const SceneObject& o : in.scene->objects)
            if (o.material == in.material) {
                model = o.model;
                break;
            }
    const glm::dmat4 inverse = glm::inverse(model);
    auto row = [](const glm::dmat4& a, int i) {
        return gpu::vec4(float(a[0][i]), float(a[1][i]), float(a[2][i]), float(a[3][i]));
    };
    p.vectorB = row(model, 0);
    p.scalars = row(model, 1);
    p.scalarsB = row(model, 2);
    p.colorC = row(inverse, 0);
    p.bakeOrigin = row(inverse, 1);
    p.bakeInvExtent = row(inverse, 2);
}

}  // namespace

gpu::MaterialParams StripesKind::pack(const MaterialDesc& m, const PackInputs& in) const {
    gpu::MaterialParams p{};
    p.colorA = gpu::vec4(glm::vec3(m.vector("color0")), 1.0f);
    p.colorB = gpu::vec4(glm::vec3(m.vector("color1")), 1.0f);
    p.vectorA = gpu::vec4(glm::vec3(m.vector("axis")), float(m.scalar("width")));
    // x = 1: box-filter over the footprint ("antialias": true).
    p.integers = gpu::uvec4(m.option("antialias") == "true" ? 1u : 0u, 0u, 0u, 0u);
    if (in.defect("stripes-world-space")) packWorldRoundTrip(p, in);
    return p;
}

// Equal colours (as packed: float32, which the shader sees) make (1 - t) c + t c = c for every t,
// so no pattern is evaluated.
uint32_t StripesKind::variant(const MaterialDesc& m) const {
    if (glm::vec3(m.vector("color0")) == glm::vec3(m.vector("color1"))) return kUniform;
    return m.option("blend") == "hard" ? kHard : kSmooth;
}

std::string StripesKind::variantName(uint32_t variant) const {
    return variant == kUniform ? "uniform (both colours equal)"
           : variant == kHard  ? "hard"
                               : "smooth";
}

}  // namespace texmap
