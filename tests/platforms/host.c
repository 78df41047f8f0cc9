/* A minimal FMI host, compiled for each platform the FMUs carry a library for (natively,
 * with mingw-w64 for wine, for aarch64 for qemu-user) so that tests/platforms.rs can compare
 * what the libraries compute. It loads SegmentedProjectile's library, instantiates it for FMI
 * 2.0 or 3.0, model exchange or co-simulation, sets the impact speed U0, steps through the
 * impact in fixed steps (model exchange: explicit Euler on the FMU's derivatives; the event
 * indicators are not used, as the comparison is of one platform against another), and prints
 * the peak of C_body, its time and the last C_body, each to 17 significant digits.
 *
 * usage: host LIBRARY 2|3 me|cs TOKEN NX VR_U0 VR_C_BODY U0 STOP STEP [RESOURCES]
 * (RESOURCES: the fmuResourceLocation URI for FMI 2.0, the resourcePath for 3.0.)
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2FunctionTypes.h"
#include "fmi3FunctionTypes.h"

#ifdef _WIN32
#include <windows.h>
static void *library;
static int open_library(const char *path) { return (library = LoadLibraryA(path)) != NULL; }
static void *symbol(const char *name) { return (void *)GetProcAddress((HMODULE)library, name); }
#else
#include <dlfcn.h>
static void *library;
static int open_library(const char *path) { return (library = dlopen(path, RTLD_NOW)) != NULL; }
static void *symbol(const char *name) { return dlsym(library, name); }
#endif

/* The function `name` of the library, or exit naming it. */
static void *get(const char *name) {
    void *f = symbol(name);
    if (!f) {
        fprintf(stderr, "host: the library does not export %s\n", name);
        exit(2);
    }
    return f;
}

/* Exit naming the call when a status is not OK (0 in both versions). */
static void ok(int status, const char *call) {
    if (status != 0) {
        fprintf(stderr, "host: %s returned status %d\n", call, status);
        exit(3);
    }
}
#define CALL(version, name, ...) ok(((version##name##TYPE *)get(#version #name))(__VA_ARGS__), #name)

static void logger2(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                 fmi2String category, fmi2String message, ...) {
    va_list args;
    (void)env;
    va_start(args, message);
    fprintf(stderr, "[%s %d %s] ", name, (int)status, category);
    vfprintf(stderr, message, args);
    fputc('\n', stderr);
    va_end(args);
}

static void logger3(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                 fmi3String message) {
    (void)env;
    fprintf(stderr, "[%d %s] %s\n", (int)status, category, message);
}

/* What the run keeps: the peak of C_body, when, and the last value. */
struct peak {
    double max, t_max, last;
};

static void record(struct peak *p, double t, double c) {
    if (c > p->max) {
        p->max = c;
        p->t_max = t;
    }
    p->last = c;
}

struct run {
    const char *token, *resources;
    int me;
    size_t nx;
    unsigned vr_u0, vr_c;
    double u0, stop, step;
};

static struct peak run2(const struct run *r) {
    fmi2CallbackFunctions cb = {logger2, calloc, free, NULL, NULL};
    fmi2Component c = ((fmi2InstantiateTYPE *)get("fmi2Instantiate"))(
        "host", r->me ? fmi2ModelExchange : fmi2CoSimulation, r->token, r->resources, &cb, fmi2False,
        fmi2False);
    if (!c) {
        fprintf(stderr, "host: fmi2Instantiate returned NULL\n");
        exit(3);
    }
    fmi2ValueReference u0 = r->vr_u0, cb_vr = r->vr_c;
    CALL(fmi2, SetReal, c, &u0, 1, &r->u0);
    CALL(fmi2, SetupExperiment, c, fmi2False, 0.0, 0.0, fmi2True, r->stop);
    CALL(fmi2, EnterInitializationMode, c);
    CALL(fmi2, ExitInitializationMode, c);
    double *x = calloc(r->nx, sizeof *x), *dx = calloc(r->nx, sizeof *dx), value;
    struct peak p = {-1e300, 0.0, 0.0};
    if (r->me) {
        fmi2EventInfo info = {fmi2True};
        while (info.newDiscreteStatesNeeded) CALL(fmi2, NewDiscreteStates, c, &info);
        CALL(fmi2, EnterContinuousTimeMode, c);
    }
    long steps = (long)(r->stop / r->step + 0.5);
    for (long i = 1; i <= steps; i++) {
        double t = i * r->step;
        if (r->me) {
            fmi2Boolean event, terminate;
            CALL(fmi2, GetContinuousStates, c, x, r->nx);
            CALL(fmi2, GetDerivatives, c, dx, r->nx);
            for (size_t j = 0; j < r->nx; j++) x[j] += r->step * dx[j];
            CALL(fmi2, SetTime, c, t);
            CALL(fmi2, SetContinuousStates, c, x, r->nx);
            CALL(fmi2, CompletedIntegratorStep, c, fmi2True, &event, &terminate);
        } else {
            CALL(fmi2, DoStep, c, t - r->step, r->step, fmi2True);
        }
        CALL(fmi2, GetReal, c, &cb_vr, 1, &value);
        record(&p, t, value);
    }
    CALL(fmi2, Terminate, c);
    ((fmi2FreeInstanceTYPE *)get("fmi2FreeInstance"))(c);
    free(x);
    free(dx);
    return p;
}

static fmi3Instance instantiate3(const struct run *r) {
    fmi3Instance c =
        r->me ? ((fmi3InstantiateModelExchangeTYPE *)get("fmi3InstantiateModelExchange"))(
                    "host", r->token, r->resources, fmi3False, fmi3False, NULL, logger3)
              : ((fmi3InstantiateCoSimulationTYPE *)get("fmi3InstantiateCoSimulation"))(
                    "host", r->token, r->resources, fmi3False, fmi3False, fmi3False, fmi3False, NULL, 0,
                    NULL, logger3, NULL);
    if (!c) {
        fprintf(stderr, "host: fmi3Instantiate returned NULL\n");
        exit(3);
    }
    return c;
}

static struct peak run3(const struct run *r) {
    fmi3Instance c = instantiate3(r);
    fmi3ValueReference u0 = r->vr_u0, cb_vr = r->vr_c;
    CALL(fmi3, SetFloat64, c, &u0, 1, &r->u0, 1);
    CALL(fmi3, EnterInitializationMode, c, fmi3False, 0.0, 0.0, fmi3True, r->stop);
    CALL(fmi3, ExitInitializationMode, c);
    double *x = calloc(r->nx, sizeof *x), *dx = calloc(r->nx, sizeof *dx), value;
    struct peak p = {-1e300, 0.0, 0.0};
    if (r->me) {
        fmi3Boolean update = fmi3True, terminate, nominals, values, defined;
        fmi3Float64 next;
        while (update)
            CALL(fmi3, UpdateDiscreteStates, c, &update, &terminate, &nominals, &values, &defined,
                 &next);
        CALL(fmi3, EnterContinuousTimeMode, c);
    }
    long steps = (long)(r->stop / r->step + 0.5);
    for (long i = 1; i <= steps; i++) {
        double t = i * r->step;
        if (r->me) {
            fmi3Boolean event, terminate;
            CALL(fmi3, GetContinuousStates, c, x, r->nx);
            CALL(fmi3, GetContinuousStateDerivatives, c, dx, r->nx);
            for (size_t j = 0; j < r->nx; j++) x[j] += r->step * dx[j];
            CALL(fmi3, SetTime, c, t);
            CALL(fmi3, SetContinuousStates, c, x, r->nx);
            CALL(fmi3, CompletedIntegratorStep, c, fmi3True, &event, &terminate);
        } else {
            fmi3Boolean event, terminate, early;
            fmi3Float64 reached;
            CALL(fmi3, DoStep, c, t - r->step, r->step, fmi3True, &event, &terminate, &early,
                 &reached);
        }
        CALL(fmi3, GetFloat64, c, &cb_vr, 1, &value, 1);
        record(&p, t, value);
    }
    CALL(fmi3, Terminate, c);
    ((fmi3FreeInstanceTYPE *)get("fmi3FreeInstance"))(c);
    free(x);
    free(dx);
    return p;
}

int main(int argc, char **argv) {
    if (argc != 11 && argc != 12) {
        fprintf(stderr,
                "usage: host LIBRARY 2|3 me|cs TOKEN NX VR_U0 VR_C_BODY U0 STOP STEP [RESOURCES]\n");
        return 1;
    }
    if (!open_library(argv[1])) {
        fprintf(stderr, "host: cannot load %s\n", argv[1]);
        return 2;
    }
    struct run r = {argv[4], argc == 12 ? argv[11] : NULL, strcmp(argv[3], "me") == 0, (size_t)atol(argv[5]),
                    (unsigned)atol(argv[6]), (unsigned)atol(argv[7]), atof(argv[8]),
                    atof(argv[9]), atof(argv[10])};
    struct peak p = strcmp(argv[2], "3") == 0 ? run3(&r) : run2(&r);
    printf("%.17g %.17g %.17g\n", p.max, p.t_max, p.last);
    return 0;
}
