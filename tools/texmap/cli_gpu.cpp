// The command line's device pieces (cli.h): opening the device with the validation layer as asked,
// and the renderer options from the arguments. Apart from cli.cpp so that the argument parser
// builds and links without Vulkan (the command-line fuzz target, tests/fuzz/cli_args_fuzz.cpp).
#include <cstdio>
#include <cstdlib>

#include "cli.h"

namespace texmap::cli {

Result<Gpu> openGpu(const Args& a) {
    DeviceOptions options;
    options.device = a.device;
    // Every capture runs with the validation layer: it is required unless --no-validate (the
    // benchmarks default to off), and a missing layer is an error naming the package.
    options.validate = a.validate != 0;
    options.requireValidation = a.validate != 0;
    options.synchronizationValidation = a.syncValidation;
    Gpu gpu;
    TEXMAP_TRY_ASSIGN(gpu.context, Context::create(options));
    if (a.validate == 1 && !gpu.context->validationEnabled())
        return makeError("--validate: VK_LAYER_KHRONOS_validation is " +
                         gpu.context->validationState());
    gpu.compiler = std::make_unique<ShaderCompiler>(
        a.shaders.empty() ? ShaderCompiler::defaultShaderDir() : a.shaders,
        a.cache.empty() ? ShaderCompiler::defaultCacheDir() : a.cache);
    return gpu;
}

void printDevice(const Context& ctx) {
    const char* threads = std::getenv("LP_NUM_THREADS");
    std::printf("device: %s (%s), driver %s, validation %s%s%s\n", ctx.info().name.c_str(),
                ctx.info().type.c_str(), ctx.info().driver.c_str(), ctx.validationState().c_str(),
                threads ? ", LP_NUM_THREADS=" : "", threads ? threads : "");
}

Result<Gpu> openBenchmarkGpu(Args& a) {
    if (a.validate == -1) a.validate = 0;
    TEXMAP_TRY_ASSIGN(Gpu gpu, openGpu(a));
    printDevice(*gpu.context);
    const char* threads = std::getenv("LP_NUM_THREADS");
    std::printf("LP_NUM_THREADS=%s\n", threads ? threads : "(unset: lavapipe uses all cores)");
    return gpu;
}

int checkValidation(const Context& ctx) {
    if (ctx.validationMessages() == 0) return 0;
    std::fprintf(stderr, "texmap: the validation layer reported %llu message(s)\n",
                 (unsigned long long)ctx.validationMessages());
    return kExitValidation;
}

RendererOptions rendererOptions(const Args& a) {
    RendererOptions options;
    options.defects.insert(a.defects.begin(), a.defects.end());
    options.soup = a.soup;
    options.wireframe = a.wireframe;
    options.path = a.path;
    return options;
}

}  // namespace texmap::cli
