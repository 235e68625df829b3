/* FMI 2.0 co-simulation life cycles through dynamic loading, one source for every platform:
 * dlopen/dlsym on Linux, LoadLibrary/GetProcAddress on Windows (run under Wine here).
 *
 * The same checks run on the host, inside an old-distribution root (tools/portability.sh) and
 * under Wine (tools/win64.sh):
 *   - every function of fmi2Functions.h is found; version "2.0", platform "default";
 *   - a wrong GUID is refused with a logged reason;
 *   - for each CASE: instantiate, set the case's parameters, set up the experiment, set every
 *     input to its start value in initialisation mode, initialise, step to the stop time with
 *     every Real input with a non-zero start raised by 0.1 % at half time, record every
 *     output each 0.1 s; at half time take an FMU state and serialize it, then roll back twice
 *     (fmi2SetFMUstate, and fmi2DeSerializeFMUstate of the bytes) and check that the second
 *     half is repeated bit for bit (outputs and serialized state);
 *   - bad input answered with fmi2Error and a logged reason: a NaN input, a NaN and a
 *     negative step size, a null value pointer, a step before initialisation (wrong state), a
 *     corrupted serialized state; then free;
 *   - optionally (--panic-probe, library from examples/panic_probe.rs) a panic inside the
 *     library is caught: fmi2Error, its message logged, destructors run, the process goes on;
 *   - N load/instantiate/step/free/unload cycles of the library.
 * stdout gets the recorded outputs as exact bit patterns ("rec" lines) so that runs on
 * different platforms can be compared (tools/compare_runs.py); stderr gets the FMU's log.
 *
 * usage: fmi2_lifecycle [--cycles N] [--stop T] [--panic-probe] <library> <modelDescription.xml>
 *                       <resource URI> CASE...
 *   CASE = LABEL[=REF][:name=value[;name=value]...]
 *   parameters are set by name (type from the model description); with =REF the case's
 *   outputs must equal those of the earlier case REF bit for bit (e.g. a machine file given
 *   by path against the same preset given by name).
 */
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2FunctionTypes.h"

#ifdef _WIN32
#include <fcntl.h>
#include <io.h>
#include <windows.h>
typedef HMODULE lib_t;
static lib_t lib_open(const char *path) { return LoadLibraryA(path); }
static void *lib_sym(lib_t lib, const char *name) {
    FARPROC f = GetProcAddress(lib, name);
    void *p;
    memcpy(&p, &f, sizeof p);
    return p;
}
static void lib_close(lib_t lib) { FreeLibrary(lib); }
static const char *lib_error(void) {
    static char buf[64];
    snprintf(buf, sizeof buf, "Windows error %lu", (unsigned long)GetLastError());
    return buf;
}
#else
#include <dlfcn.h>
typedef void *lib_t;
static lib_t lib_open(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *lib_sym(lib_t lib, const char *name) { return dlsym(lib, name); }
static void lib_close(lib_t lib) { dlclose(lib); }
static const char *lib_error(void) { return dlerror(); }
#endif

/* ------------------------------------------------------------------ checks and logging */

static int checks = 0, failures = 0;

#define CHECK(cond, ...)                                                    \
    do {                                                                    \
        checks++;                                                           \
        if (!(cond)) {                                                      \
            failures++;                                                     \
            fprintf(stderr, "FAILED (%s:%d): ", __FILE__, __LINE__);        \
            fprintf(stderr, __VA_ARGS__);                                   \
            fprintf(stderr, "\n");                                          \
        }                                                                   \
    } while (0)

static int errors_logged = 0;
static char last_error[4096];

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    (void)env;
    char buf[4096];
    va_list ap;
    va_start(ap, message);
    vsnprintf(buf, sizeof buf, message, ap);
    va_end(ap);
    if (status >= fmi2Error) {
        errors_logged++;
        snprintf(last_error, sizeof last_error, "%s", buf);
    }
    fprintf(stderr, "  [%s] %s (status %d): %s\n", category, name, (int)status, buf);
}

/* An error was returned and exactly one more error was logged, whose text holds `needle`. */
static int refused(fmi2Status s, int logged_before, const char *needle) {
    return s == fmi2Error && errors_logged == logged_before + 1 && strstr(last_error, needle) != NULL;
}

/* ------------------------------------------------------------------ model description */

enum vtype { T_REAL, T_INTEGER, T_BOOLEAN, T_STRING, T_ENUM, T_OTHER };

typedef struct {
    char name[256];
    char causality[32];
    char start[512];
    fmi2ValueReference vr;
    enum vtype type;
} var_t;

static var_t *vars = NULL;
static size_t nvars = 0;
static char guid[128];

static char *read_file(const char *path) {
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    if (fseek(f, 0, SEEK_END) != 0) { fclose(f); return NULL; }
    long n = ftell(f);
    if (n < 0 || n > (64L << 20)) { fclose(f); return NULL; }
    rewind(f);
    char *s = malloc((size_t)n + 1);
    if (s && fread(s, 1, (size_t)n, f) != (size_t)n) { free(s); s = NULL; }
    if (s) s[n] = 0;
    fclose(f);
    return s;
}

/* Value of attribute `attr` inside the tag starting at `tag` (up to its '>'), unescaped. */
static int attribute(const char *tag, const char *attr, char *out, size_t cap) {
    size_t alen = strlen(attr);
    const char *p = tag;
    while (*p && *p != '>') {
        if (*p == '"') { /* skip a quoted value */
            p = strchr(p + 1, '"');
            if (!p) return 0;
            p++;
            continue;
        }
        if ((p[-1] == ' ' || p[-1] == '\n' || p[-1] == '\t' || p[-1] == '\r') && strncmp(p, attr, alen) == 0 &&
            p[alen] == '=' && p[alen + 1] == '"') {
            const char *v = p + alen + 2;
            size_t k = 0;
            while (*v && *v != '"' && k + 1 < cap) {
                if (*v == '&') {
                    const char *ents[][2] = {{"&lt;", "<"}, {"&gt;", ">"}, {"&amp;", "&"}, {"&quot;", "\""}, {"&apos;", "'"}};
                    int hit = 0;
                    for (size_t e = 0; e < 5; e++) {
                        size_t el = strlen(ents[e][0]);
                        if (strncmp(v, ents[e][0], el) == 0) { out[k++] = ents[e][1][0]; v += el; hit = 1; break; }
                    }
                    if (hit) continue;
                }
                out[k++] = *v++;
            }
            out[k] = 0;
            return 1;
        }
        p++;
    }
    return 0;
}

static const char *tag_end(const char *p) {
    while (*p && *p != '>') {
        if (*p == '"') { p = strchr(p + 1, '"'); if (!p) return NULL; }
        p++;
    }
    return *p ? p : NULL;
}

static int parse_description(const char *path) {
    char *xml = read_file(path);
    if (!xml) { fprintf(stderr, "cannot read %s\n", path); return 0; }
    const char *root = strstr(xml, "<fmiModelDescription");
    if (!root || !attribute(root, "guid", guid, sizeof guid)) { free(xml); return 0; }
    size_t cap = 64;
    vars = calloc(cap, sizeof *vars);
    for (const char *p = strstr(xml, "<ScalarVariable"); p; p = strstr(p + 1, "<ScalarVariable")) {
        if (nvars == cap) { cap *= 2; vars = realloc(vars, cap * sizeof *vars); }
        var_t *v = &vars[nvars];
        memset(v, 0, sizeof *v);
        char vr[32];
        if (!attribute(p, "name", v->name, sizeof v->name) || !attribute(p, "valueReference", vr, sizeof vr)) break;
        v->vr = (fmi2ValueReference)strtoul(vr, NULL, 10);
        if (!attribute(p, "causality", v->causality, sizeof v->causality)) strcpy(v->causality, "local");
        const char *e = tag_end(p);
        if (!e) break;
        const char *t = e + 1;
        while (*t == ' ' || *t == '\n' || *t == '\r' || *t == '\t') t++;
        v->type = !strncmp(t, "<Real", 5) ? T_REAL : !strncmp(t, "<Integer", 8) ? T_INTEGER
                : !strncmp(t, "<Boolean", 8) ? T_BOOLEAN : !strncmp(t, "<String", 7) ? T_STRING
                : !strncmp(t, "<Enumeration", 12) ? T_ENUM : T_OTHER;
        attribute(t, "start", v->start, sizeof v->start);
        nvars++;
    }
    free(xml);
    return nvars > 0;
}

static const var_t *find_var(const char *name) {
    for (size_t i = 0; i < nvars; i++)
        if (strcmp(vars[i].name, name) == 0) return &vars[i];
    return NULL;
}

/* ------------------------------------------------------------------ the library */

#define FMI2_FUNCTIONS(X)                                                                      \
    X(GetTypesPlatform) X(GetVersion) X(SetDebugLogging) X(Instantiate) X(FreeInstance)         \
    X(SetupExperiment) X(EnterInitializationMode) X(ExitInitializationMode) X(Terminate)        \
    X(Reset) X(GetReal) X(GetInteger) X(GetBoolean) X(GetString) X(SetReal) X(SetInteger)       \
    X(SetBoolean) X(SetString) X(GetFMUstate) X(SetFMUstate) X(FreeFMUstate)                   \
    X(SerializedFMUstateSize) X(SerializeFMUstate) X(DeSerializeFMUstate)                      \
    X(GetDirectionalDerivative) X(SetRealInputDerivatives) X(GetRealOutputDerivatives)         \
    X(DoStep) X(CancelStep) X(GetStatus) X(GetRealStatus) X(GetIntegerStatus)                  \
    X(GetBooleanStatus) X(GetStringStatus)

typedef struct {
    lib_t lib;
#define FIELD(n) fmi2##n##TYPE *n;
    FMI2_FUNCTIONS(FIELD)
#undef FIELD
} fmu_t;

static int load(const char *path, fmu_t *f, int report) {
    memset(f, 0, sizeof *f);
    f->lib = lib_open(path);
    if (!f->lib) {
        fprintf(stderr, "cannot load %s: %s\n", path, lib_error());
        return 0;
    }
    int missing = 0;
#define RESOLVE(n)                                                                      \
    f->n = (fmi2##n##TYPE *)lib_sym(f->lib, "fmi2" #n);                                 \
    if (!f->n) { missing++; if (report) fprintf(stderr, "missing symbol fmi2%s\n", #n); }
    FMI2_FUNCTIONS(RESOLVE)
#undef RESOLVE
    return missing == 0;
}

static fmi2CallbackFunctions callbacks = {logger, NULL, NULL, NULL, NULL};

/* ------------------------------------------------------------------ cases */

static double STOP = 1.0;
static const double H = 0.01;
#define MAX_CASES 16

typedef struct {
    char label[64], ref[64], params[1024];
    double *rec; /* samples x outputs */
    size_t nsamples;
} case_t;

static fmi2ValueReference *out_vr = NULL, *in_real_vr = NULL, *in_bool_vr = NULL;
static double *in_real_start = NULL;
static fmi2Boolean *in_bool_start = NULL;
static size_t nout = 0, nin_real = 0, nin_bool = 0;
static const char **out_name = NULL;

static void index_variables(void) {
    out_vr = calloc(nvars, sizeof *out_vr);
    out_name = calloc(nvars, sizeof *out_name);
    in_real_vr = calloc(nvars, sizeof *in_real_vr);
    in_real_start = calloc(nvars, sizeof *in_real_start);
    in_bool_vr = calloc(nvars, sizeof *in_bool_vr);
    in_bool_start = calloc(nvars, sizeof *in_bool_start);
    for (size_t i = 0; i < nvars; i++) {
        const var_t *v = &vars[i];
        if (!strcmp(v->causality, "output") && v->type == T_REAL) {
            out_name[nout] = v->name;
            out_vr[nout++] = v->vr;
        } else if (!strcmp(v->causality, "input") && v->type == T_REAL) {
            in_real_start[nin_real] = strtod(v->start, NULL);
            in_real_vr[nin_real++] = v->vr;
        } else if (!strcmp(v->causality, "input") && v->type == T_BOOLEAN) {
            in_bool_start[nin_bool] = !strcmp(v->start, "true") || !strcmp(v->start, "1");
            in_bool_vr[nin_bool++] = v->vr;
        }
    }
}

static int set_param(const fmu_t *f, fmi2Component c, const char *name, const char *value) {
    const var_t *v = find_var(name);
    if (!v) { fprintf(stderr, "unknown parameter %s\n", name); return 0; }
    switch (v->type) {
    case T_REAL: { double x = strtod(value, NULL); return f->SetReal(c, &v->vr, 1, &x) == fmi2OK; }
    case T_INTEGER:
    case T_ENUM: { fmi2Integer x = (fmi2Integer)strtol(value, NULL, 10); return f->SetInteger(c, &v->vr, 1, &x) == fmi2OK; }
    case T_BOOLEAN: { fmi2Boolean x = !strcmp(value, "true") || !strcmp(value, "1"); return f->SetBoolean(c, &v->vr, 1, &x) == fmi2OK; }
    case T_STRING: { fmi2String x = value; return f->SetString(c, &v->vr, 1, &x) == fmi2OK; }
    default: return 0;
    }
}

static int set_params(const fmu_t *f, fmi2Component c, const char *params) {
    char buf[1024];
    snprintf(buf, sizeof buf, "%s", params);
    for (char *tok = strtok(buf, ";"); tok; tok = strtok(NULL, ";")) {
        char *eq = strchr(tok, '=');
        if (!eq) { fprintf(stderr, "bad parameter assignment '%s'\n", tok); return 0; }
        *eq = 0;
        if (!set_param(f, c, tok, eq + 1)) return 0;
    }
    return 1;
}

/* Instantiate, set parameters, set up, set the start inputs, initialise. */
static fmi2Component start(const fmu_t *f, const char *uri, const char *params) {
    fmi2Component c = f->Instantiate("lifecycle", fmi2CoSimulation, guid, uri, &callbacks, fmi2False, fmi2False);
    if (!c) return NULL;
    int ok = set_params(f, c, params) && f->SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, STOP) == fmi2OK &&
             f->EnterInitializationMode(c) == fmi2OK &&
             (nin_real == 0 || f->SetReal(c, in_real_vr, nin_real, in_real_start) == fmi2OK) &&
             (nin_bool == 0 || f->SetBoolean(c, in_bool_vr, nin_bool, in_bool_start) == fmi2OK) &&
             f->ExitInitializationMode(c) == fmi2OK;
    if (!ok) { f->FreeInstance(c); return NULL; }
    return c;
}

/* Steps k0..k1-1 (t = k H); records each 10th step into rec (if not NULL). */
static int run(const fmu_t *f, fmi2Component c, long k0, long k1, double *rec) {
    for (long k = k0; k < k1; k++) {
        if (f->DoStep(c, (double)k * H, H, fmi2True) != fmi2OK) return 0;
        if (rec && (k + 1) % 10 == 0 && f->GetReal(c, out_vr, nout, rec + (size_t)((k + 1) / 10 - 1) * nout) != fmi2OK)
            return 0;
    }
    return 1;
}

static int same_bits(const double *a, const double *b, size_t n) { return memcmp(a, b, n * sizeof *a) == 0; }

static uint64_t bits(double x) { uint64_t u; memcpy(&u, &x, sizeof u); return u; }

static void run_case(const fmu_t *f, const char *uri, case_t *cs, case_t *cases, size_t ncases) {
    long n = lround(STOP / H), half = n / 2;
    cs->nsamples = (size_t)(n / 10);
    cs->rec = calloc(cs->nsamples * nout + 1, sizeof(double));
    double *again = calloc(cs->nsamples * nout + 1, sizeof(double));
    fprintf(stderr, "case %s (%s)\n", cs->label, cs->params[0] ? cs->params : "defaults");
    fmi2Component c = start(f, uri, cs->params);
    CHECK(c != NULL, "%s: instantiation and initialisation", cs->label);
    if (!c) { free(again); return; }

    int ok = run(f, c, 0, half, cs->rec);
    /* the inputs move by 0.1 % at half time */
    double *moved = calloc(nin_real + 1, sizeof(double));
    for (size_t i = 0; i < nin_real; i++) moved[i] = in_real_start[i] * 1.001;
    ok = ok && (nin_real == 0 || f->SetReal(c, in_real_vr, nin_real, moved) == fmi2OK);
    free(moved);
    fmi2FMUstate mid = NULL, mid2 = NULL;
    size_t size = 0, size_end = 0;
    ok = ok && f->GetFMUstate(c, &mid) == fmi2OK && f->SerializedFMUstateSize(c, mid, &size) == fmi2OK;
    fmi2Byte *ser = calloc(size + 1, 1);
    ok = ok && f->SerializeFMUstate(c, mid, ser, size) == fmi2OK;
    ok = ok && run(f, c, half, n, cs->rec);
    CHECK(ok, "%s: run to %g s with a state taken at half time", cs->label, STOP);

    /* serialized state at the end, for the comparison after the rollbacks */
    fmi2FMUstate end = NULL;
    fmi2Byte *ser_end = NULL, *ser_again = NULL;
    if (ok && f->GetFMUstate(c, &end) == fmi2OK && f->SerializedFMUstateSize(c, end, &size_end) == fmi2OK) {
        ser_end = calloc(size_end + 1, 1);
        ser_again = calloc(size_end + 1, 1);
        ok = f->SerializeFMUstate(c, end, ser_end, size_end) == fmi2OK;
    } else ok = 0;
    CHECK(ok, "%s: state at the end serialized", cs->label);

    for (int way = 0; way < 2 && ok; way++) {
        const char *how = way == 0 ? "fmi2SetFMUstate" : "fmi2DeSerializeFMUstate";
        memcpy(again, cs->rec, cs->nsamples * nout * sizeof(double));
        for (size_t i = (size_t)(half / 10) * nout; i < cs->nsamples * nout; i++) again[i] = NAN;
        int r;
        if (way == 0) r = f->SetFMUstate(c, mid) == fmi2OK;
        else r = f->DeSerializeFMUstate(c, ser, size, &mid2) == fmi2OK && f->SetFMUstate(c, mid2) == fmi2OK;
        r = r && run(f, c, half, n, again);
        size_t s2 = 0;
        r = r && f->GetFMUstate(c, &end) == fmi2OK && f->SerializedFMUstateSize(c, end, &s2) == fmi2OK && s2 == size_end &&
            f->SerializeFMUstate(c, end, ser_again, s2) == fmi2OK;
        CHECK(r, "%s: rollback with %s and rerun", cs->label, how);
        CHECK(r && same_bits(cs->rec, again, cs->nsamples * nout), "%s: outputs after the rollback (%s) differ", cs->label, how);
        CHECK(r && memcmp(ser_end, ser_again, size_end) == 0, "%s: state after the rollback (%s) differs", cs->label, how);
    }
    fmi2FMUstate all[3] = {mid, mid2, end};
    for (int i = 0; i < 3; i++) if (all[i]) CHECK(f->FreeFMUstate(c, &all[i]) == fmi2OK, "%s: free state", cs->label);
    CHECK(f->Terminate(c) == fmi2OK, "%s: terminate", cs->label);
    f->FreeInstance(c);

    if (cs->ref[0]) {
        const case_t *r = NULL;
        for (size_t i = 0; i < ncases; i++) if (!strcmp(cases[i].label, cs->ref)) r = &cases[i];
        CHECK(r && r->rec && same_bits(r->rec, cs->rec, cs->nsamples * nout), "%s: outputs differ from case %s", cs->label, cs->ref);
    }
    printf("case %s state_bytes %zu\n", cs->label, size_end);
    for (size_t s = 0; s < cs->nsamples; s++)
        for (size_t j = 0; j < nout; j++) {
            double x = cs->rec[s * nout + j];
            printf("rec %s %.2f %s %016llx %.17g\n", cs->label, (double)(s + 1) * 10 * H, out_name[j],
                   (unsigned long long)bits(x), x);
        }
    free(again);
    free(ser);
    free(ser_end);
    free(ser_again);
}

/* ------------------------------------------------------------------ bad input */

static void bad_input(const fmu_t *f, const char *uri) {
    fprintf(stderr, "bad input (errors expected below)\n");
    int before;
    fmi2Component c;
    if (nin_real > 0) {
        c = start(f, uri, "");
        CHECK(c != NULL, "instance for the NaN input");
        if (c) {
            double nan = NAN;
            before = errors_logged;
            CHECK(refused(f->SetReal(c, &in_real_vr[0], 1, &nan), before, "finite"), "NaN input not refused with a logged reason");
            before = errors_logged;
            CHECK(refused(f->DoStep(c, 0.0, H, fmi2True), before, "state"), "step after an error not refused with a logged reason");
            f->FreeInstance(c);
        }
    }
    double steps[2] = {NAN, -H};
    for (int i = 0; i < 2; i++) {
        c = start(f, uri, "");
        CHECK(c != NULL, "instance for a bad step size");
        if (!c) continue;
        before = errors_logged;
        fmi2Status s = f->DoStep(c, 0.0, steps[i], fmi2True);
        CHECK(s >= fmi2Discard && errors_logged == before + 1, "step size %g not refused with a logged reason", steps[i]);
        f->FreeInstance(c);
    }
    c = start(f, uri, "");
    CHECK(c != NULL, "instance for a null pointer");
    if (c && nout > 0) {
        before = errors_logged;
        CHECK(refused(f->GetReal(c, out_vr, 1, NULL), before, "null"), "null value pointer not refused with a logged reason");
    }
    if (c) f->FreeInstance(c);

    c = f->Instantiate("wrong-state", fmi2CoSimulation, guid, uri, &callbacks, fmi2False, fmi2False);
    CHECK(c != NULL, "instance for the wrong state");
    if (c) {
        before = errors_logged;
        CHECK(refused(f->DoStep(c, 0.0, H, fmi2True), before, "state"), "fmi2DoStep before initialisation not refused with a logged reason");
        f->FreeInstance(c);
    }

    c = start(f, uri, "");
    CHECK(c != NULL, "instance for a corrupted state");
    if (c) {
        fmi2FMUstate s = NULL, s2 = NULL;
        size_t size = 0;
        if (f->GetFMUstate(c, &s) == fmi2OK && f->SerializedFMUstateSize(c, s, &size) == fmi2OK && size > 16) {
            fmi2Byte *b = calloc(size, 1);
            CHECK(f->SerializeFMUstate(c, s, b, size) == fmi2OK, "serialize");
            b[size / 2] ^= 0x5a;
            before = errors_logged;
            fmi2Status st = f->DeSerializeFMUstate(c, b, size, &s2);
            CHECK(st >= fmi2Error && errors_logged == before + 1, "a corrupted serialized state was accepted or not logged");
            free(b);
        } else CHECK(0, "state size");
        f->FreeInstance(c);
    }
}

/* ------------------------------------------------------------------ a panic inside the library */

static void panic_probe(const fmu_t *f, const char *uri) {
    typedef fmi2Status probe_t(fmi2Component);
    typedef size_t dropped_t(void);
    probe_t *probe = (probe_t *)lib_sym(f->lib, "hgTestPanic");
    dropped_t *dropped = (dropped_t *)lib_sym(f->lib, "hgTestPanicDropped");
    CHECK(probe && dropped, "the library has no hgTestPanic/hgTestPanicDropped (examples/panic_probe.rs)");
    if (!probe || !dropped) return;
    fprintf(stderr, "panic probe (an internal error is expected below)\n");
    fmi2Component c = start(f, uri, "");
    CHECK(c != NULL, "instance for the panic probe");
    if (!c) return;
    int before = errors_logged;
    CHECK(refused(probe(c), before, "deliberate test panic at depth 4"), "the panic was not turned into fmi2Error with its message logged");
    CHECK(dropped() == 5, "unwinding ran %zu destructors instead of 5", dropped());
    before = errors_logged;
    CHECK(refused(f->DoStep(c, 0.0, H, fmi2True), before, "state"), "the instance is not in the error state after the panic");
    CHECK(f->Reset(c) == fmi2OK, "reset after the panic");
    f->FreeInstance(c);
    c = start(f, uri, "");
    CHECK(c != NULL && f->DoStep(c, 0.0, H, fmi2True) == fmi2OK, "a new instance after the panic");
    if (c) f->FreeInstance(c);
    printf("panic caught: fmi2Error, message logged, %zu destructors run\n", dropped());
}

/* ------------------------------------------------------------------ main */

int main(int argc, char **argv) {
#ifdef _WIN32
    _setmode(_fileno(stdout), _O_BINARY);
#endif
    int cycles = 100, probe = 0, a = 1;
    for (; a < argc && !strncmp(argv[a], "--", 2); a++) {
        if (!strcmp(argv[a], "--cycles") && a + 1 < argc) cycles = atoi(argv[++a]);
        else if (!strcmp(argv[a], "--stop") && a + 1 < argc) STOP = strtod(argv[++a], NULL);
        else if (!strcmp(argv[a], "--panic-probe")) probe = 1;
        else { fprintf(stderr, "unknown option %s\n", argv[a]); return 2; }
    }
    if (argc - a < 4 || argc - a - 3 > MAX_CASES) {
        fprintf(stderr, "usage: %s [--cycles N] [--stop T] [--panic-probe] <library> <modelDescription.xml> <resource URI> CASE...\n", argv[0]);
        return 2;
    }
    const char *path = argv[a], *md = argv[a + 1], *uri = argv[a + 2];
    if (!parse_description(md)) { fprintf(stderr, "cannot parse %s\n", md); return 1; }
    index_variables();

    fmu_t f;
    CHECK(load(path, &f, 1), "every fmi2 function of fmi2Functions.h exported by %s", path);
    if (!f.lib || failures) return 1;
    CHECK(!strcmp(f.GetVersion(), "2.0") && !strcmp(f.GetTypesPlatform(), fmi2TypesPlatform),
          "version %s, platform %s", f.GetVersion(), f.GetTypesPlatform());
    int before = errors_logged;
    fmi2Component bad = f.Instantiate("c", fmi2CoSimulation, "{not-the-guid}", uri, &callbacks, fmi2False, fmi2False);
    CHECK(bad == NULL && errors_logged == before + 1 && strstr(last_error, "GUID"), "a wrong GUID was accepted or not logged");

    case_t cases[MAX_CASES];
    size_t ncases = 0;
    for (int i = a + 3; i < argc; i++) {
        case_t *cs = &cases[ncases++];
        memset(cs, 0, sizeof *cs);
        const char *spec = argv[i], *colon = strchr(spec, ':');
        size_t head = colon ? (size_t)(colon - spec) : strlen(spec);
        char h[160];
        snprintf(h, sizeof h, "%.*s", (int)head, spec);
        char *eq = strchr(h, '=');
        if (eq) { *eq = 0; snprintf(cs->ref, sizeof cs->ref, "%s", eq + 1); }
        snprintf(cs->label, sizeof cs->label, "%s", h);
        if (colon) snprintf(cs->params, sizeof cs->params, "%s", colon + 1);
        run_case(&f, uri, cs, cases, ncases - 1);
    }
    bad_input(&f, uri);
    if (probe) panic_probe(&f, uri);
    lib_close(f.lib);

    int cycled = 0;
    for (int i = 0; i < cycles; i++) {
        fmu_t g;
        if (!load(path, &g, 0)) break;
        fmi2Component c = start(&g, uri, "");
        int ok = c != NULL && g.DoStep(c, 0.0, H, fmi2True) == fmi2OK;
        if (c) g.FreeInstance(c);
        lib_close(g.lib);
        if (!ok) break;
        cycled++;
    }
    CHECK(cycled == cycles, "load/instantiate/step/free/unload cycles: %d of %d", cycled, cycles);
    printf("load/free cycles: %d\n", cycled);
    printf("lifecycle %s: %d checks, %d failed\n", failures ? "FAILED" : "OK", checks, failures);
    for (size_t i = 0; i < ncases; i++) free(cases[i].rec); /* (a clean exit under valgrind) */
    return failures ? 1 : 0;
}
