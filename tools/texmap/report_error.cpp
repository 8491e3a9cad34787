#include "report_error.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/json_reader.h"

namespace texmap::report {

Result<ErrorStats> frameError(const Frame& actual, const Frame& expected) {
    if (actual.width != expected.width || actual.height != expected.height)
        return makeError("frames differ in size: " + std::to_string(actual.width) + "x" +
                         std::to_string(actual.height) + " and " + std::to_string(expected.width) +
                         "x" + std::to_string(expected.height));
    ErrorStats s;
    const size_t n = actual.rgba.size();
    if (n == 0) return s;
    std::vector<double> largest(n);
    double sum = 0;
    for (size_t i = 0; i < n; ++i) {
        double worst = 0;
        bool bad = false;
        for (int c = 0; c < 3; ++c) {
            const double a = actual.rgba[i][c], e = expected.rgba[i][c];
            double d = 1.0;
            if (std::isfinite(a))
                d = std::abs(linearToSrgb(std::clamp(a, 0.0, 1.0)) -
                             linearToSrgb(std::clamp(e, 0.0, 1.0)));
            else
                bad = true;
            sum += d * d;
            worst = std::max(worst, d);
        }
        largest[i] = worst;
        s.nanPixels += bad ? 1 : 0;
    }
    s.rmse = 255.0 * std::sqrt(sum / (3.0 * double(n)));
    s.max = 255.0 * *std::max_element(largest.begin(), largest.end());
    // The nearest-rank percentile: the smallest value with at least 99.9% of pixels at or below.
    const size_t rank = size_t(std::ceil(0.999 * double(n))) - 1;
    std::nth_element(largest.begin(), largest.begin() + rank, largest.end());
    s.p999 = 255.0 * largest[rank];
    return s;
}

bool resolvedAgainst(double rmse, double truthRmse) {
    return std::isfinite(rmse) && std::isfinite(truthRmse) && rmse >= kResolvedFactor * truthRmse;
}

double sameSamplesTruthError() {
    return 255.0 * (1.055 / 2.4) * std::ldexp(1.0, -24);
}

}  // namespace texmap::report
