// Sanitizer builds only (MEXI_SANITIZE, preset asan): linked into every test executable and into
// the `mexi` the integration tests start, never into an ordinary build.
//
// dlclose() does nothing here, so a library loaded with dlopen() stays mapped until the process
// exits. Why: LeakSanitizer checks for leaks at exit, and symbolizes a leak's allocation stack
// then. Mesa (libGLX_mesa, swrast_dri, libgallium, libLLVM) and libglvnd load their drivers with
// dlopen() and close them again when the last context or display goes; the memory those drivers
// keep for the life of the process (compiled shaders, LLVM's caches) then shows up with frames in
// "<unknown module>", and a suppression by library name (tools/lsan.supp: leak:libLLVM, ...)
// cannot match it. With the library still mapped, its globals still point at those blocks (so
// LeakSanitizer finds most of them reachable) and what is left is attributed to the library by
// name. The project's own code never calls dlclose() (src/sim/gl_context.cc loads each GL
// platform once for the life of the process), so no test's behaviour depends on unloading.
//
// The definition in the executable takes precedence over libc's (and over the sanitizer
// runtime's interceptor) for every library, also for those loaded later, since the executable
// exports it (cmake: --export-dynamic-symbol=dlclose).

extern "C" int dlclose(void* /*handle*/) noexcept { return 0; }
