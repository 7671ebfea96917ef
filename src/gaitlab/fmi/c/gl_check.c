/* Stress driver for the sanitizer build: many instantiate/simulate/free
 * cycles of the FMI 2.0 and 3.0 interfaces (ME and CS), FMU state round
 * trips and every kind of misuse, linked directly against the FMU sources.
 * Built with -fsanitize=address,undefined, a clean exit with no report means
 * no memory error, no undefined behaviour and no leak.
 *     gl_check <cycles> <stop_time>                                        */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "fmi2Functions.h"
#include "fmi3Functions.h"
#include "gl_model.h"

static long n_messages = 0;

static void logger2(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String cat, fmi2String msg, ...)
{
    (void)env; (void)name; (void)status; (void)cat; (void)msg;
    n_messages++;
}

static void logger3(fmi3InstanceEnvironment env, fmi3Status status, fmi3String cat, fmi3String msg)
{
    (void)env; (void)status; (void)cat; (void)msg;
    n_messages++;
}

static int expect_error(int status, const char *what)
{
    if (status != fmi2Error) { fprintf(stderr, "expected an error from %s, got status %d\n", what, status); return 1; }
    return 0;
}

static int first_param_vr(void)
{
    for (int i = 0; i < GL_NVARS; i++) if (gl_vars[i].kind == GL_PARAM) return i;
    return -1;
}

static int misuse2(fmi2Component c)
{
    int bad = 0, pv = first_param_vr();
    fmi2ValueReference unknown = GL_NVARS + 7, vr = (fmi2ValueReference)pv;
    fmi2Real v = 0.0;
    bad += expect_error(fmi2GetReal(c, NULL, 1, &v), "fmi2GetReal(NULL vr)");
    bad += expect_error(fmi2GetReal(c, &unknown, 1, &v), "fmi2GetReal(unknown vr)");
    bad += expect_error(fmi2DoStep(c, 0.0, 0.1, fmi2True), "fmi2DoStep before init");
    if (pv >= 0 && gl_params[gl_vars[pv].index].has_min) {
        fmi2Real low = gl_params[gl_vars[pv].index].min - 1.0;
        bad += expect_error(fmi2SetReal(c, &vr, 1, &low), "fmi2SetReal(out of range)");
    }
    bad += expect_error(fmi2GetReal(NULL, &vr, 1, &v), "fmi2GetReal(NULL instance)");
    bad += expect_error(fmi2NewDiscreteStates(c, NULL), "fmi2NewDiscreteStates(NULL)");
    return bad;
}

static int cycle2(fmi2Type type, double stop)
{
    fmi2CallbackFunctions cb = {logger2, calloc, free, NULL, NULL};
    fmi2Component c = fmi2Instantiate("check", type, GL_GUID, "", &cb, fmi2False, fmi2False);
    if (!c) { fprintf(stderr, "fmi2Instantiate failed\n"); return 1; }
    int bad = misuse2(c);
    fmi2SetupExperiment(c, fmi2True, 1e-8, 0.0, fmi2True, stop);
    fmi2EnterInitializationMode(c);
    if (fmi2ExitInitializationMode(c) != fmi2OK) return bad + 1;
    double t = 0.0, h = stop / 200.0;
    fmi2FMUstate st = NULL;
    if (type == fmi2CoSimulation) {
        for (int k = 0; k < 200; k++, t += h) {
            if (fmi2DoStep(c, t, h, fmi2True) != fmi2OK) return bad + 1;
            if (k == 100) fmi2GetFMUstate(c, &st);
        }
        bad += expect_error(fmi2DoStep(c, t, 1.0 / 0.0, fmi2True), "fmi2DoStep(infinite step)");
        bad += expect_error(fmi2DoStep(c, t, -h, fmi2True), "fmi2DoStep(negative step)");
        bad += expect_error(fmi2DoStep(c, t, h, fmi2True), "fmi2DoStep(past the stop time)");
    } else {
        double x[GL_NX1], dx[GL_NX1], z[GL_NEV1], zprev[GL_NEV1];
        fmi2EventInfo info;
        fmi2NewDiscreteStates(c, &info);
        fmi2EnterContinuousTimeMode(c);
        fmi2GetEventIndicators(c, zprev, GL_NEV);
        double dt = h / 20.0;
        for (int k = 0; k < 4000; k++) {
            fmi2Boolean enter, term;
            fmi2GetContinuousStates(c, x, GL_NX);
            fmi2GetDerivatives(c, dx, GL_NX);
            for (int i = 0; i < GL_NX; i++) x[i] += dt * dx[i];
            t += dt;
            fmi2SetTime(c, t);
            fmi2SetContinuousStates(c, x, GL_NX);
            fmi2GetEventIndicators(c, z, GL_NEV);
            fmi2CompletedIntegratorStep(c, fmi2True, &enter, &term);
            int crossed = enter;
            for (int i = 0; i < GL_NEV; i++) crossed |= (zprev[i] > 0) != (z[i] > 0);
            if (crossed) {
                fmi2EnterEventMode(c);
                fmi2NewDiscreteStates(c, &info);
                fmi2EnterContinuousTimeMode(c);
                fmi2GetEventIndicators(c, z, GL_NEV);
            }
            memcpy(zprev, z, sizeof z);
            if (k == 2000) fmi2GetFMUstate(c, &st);
        }
    }
    size_t size = 0;
    fmi2SerializedFMUstateSize(c, st, &size);
    fmi2Byte *buf = malloc(size);
    fmi2SerializeFMUstate(c, st, buf, size);
    fmi2FMUstate copy = NULL;
    fmi2DeSerializeFMUstate(c, buf, size, &copy);
    bad += expect_error(fmi2DeSerializeFMUstate(c, buf, size - 1, &copy), "fmi2DeSerializeFMUstate(short)");
    fmi2SetFMUstate(c, copy);
    free(buf);
    fmi2FreeFMUstate(c, &st);
    fmi2FreeFMUstate(c, &copy);
    fmi2Terminate(c);
    fmi2FreeInstance(c);
    return bad;
}

static int cycle3(int cs, double stop)
{
    fmi3Instance c = cs ? fmi3InstantiateCoSimulation("check", GL_GUID, "", fmi3False, fmi3False, fmi3False, fmi3False,
                                                      NULL, 0, NULL, logger3, NULL)
                        : fmi3InstantiateModelExchange("check", GL_GUID, "", fmi3False, fmi3False, NULL, logger3);
    if (!c) { fprintf(stderr, "fmi3Instantiate failed\n"); return 1; }
    int bad = 0;
    fmi3ValueReference unknown = GL_NVARS + 3;
    fmi3Float64 v;
    fmi3Boolean b1, b2, b3, b4, b5;
    fmi3Float64 tl;
    bad += expect_error(fmi3GetFloat64(c, &unknown, 1, &v, 1), "fmi3GetFloat64(unknown vr)");
    bad += expect_error(fmi3GetFloat64(c, NULL, 1, NULL, 1), "fmi3GetFloat64(NULL)");
    bad += expect_error(fmi3DoStep(c, 0.0, 0.1, fmi3True, &b1, &b2, &b3, &tl), "fmi3DoStep before init");
    fmi3EnterInitializationMode(c, fmi3True, 1e-8, 0.0, fmi3True, stop);
    if (fmi3ExitInitializationMode(c) != fmi3OK) return bad + 1;
    fmi3FMUState st = NULL;
    double t = 0.0, h = stop / 200.0;
    if (cs) {
        for (int k = 0; k < 200; k++, t += h) {
            if (fmi3DoStep(c, t, h, fmi3True, &b1, &b2, &b3, &tl) != fmi3OK) return bad + 1;
            if (k == 100) fmi3GetFMUState(c, &st);
        }
        bad += expect_error(fmi3DoStep(c, t, h, fmi3True, NULL, &b2, &b3, &tl), "fmi3DoStep(NULL)");
    } else {
        double x[GL_NX1], dx[GL_NX1], z[GL_NEV1];
        fmi3UpdateDiscreteStates(c, &b1, &b2, &b3, &b4, &b5, &tl);
        fmi3EnterContinuousTimeMode(c);
        double dt = h / 20.0;
        for (int k = 0; k < 4000; k++) {
            fmi3GetContinuousStates(c, x, GL_NX);
            fmi3GetContinuousStateDerivatives(c, dx, GL_NX);
            for (int i = 0; i < GL_NX; i++) x[i] += dt * dx[i];
            t += dt;
            fmi3SetTime(c, t);
            fmi3SetContinuousStates(c, x, GL_NX);
            fmi3GetEventIndicators(c, z, GL_NEV);
            fmi3CompletedIntegratorStep(c, fmi3True, &b1, &b2);
            if (b1) {
                fmi3EnterEventMode(c);
                fmi3UpdateDiscreteStates(c, NULL, NULL, NULL, NULL, NULL, NULL);
                fmi3EnterContinuousTimeMode(c);
            }
            if (k == 2000) fmi3GetFMUState(c, &st);
        }
    }
    size_t size = 0;
    fmi3SerializedFMUStateSize(c, st, &size);
    fmi3Byte *buf = malloc(size);
    fmi3SerializeFMUState(c, st, buf, size);
    fmi3FMUState copy = NULL;
    fmi3DeserializeFMUState(c, buf, size, &copy);
    buf[0] ^= 0x5a;
    bad += expect_error(fmi3DeserializeFMUState(c, buf, size, &copy), "fmi3DeserializeFMUState(corrupt)");
    fmi3SetFMUState(c, copy);
    free(buf);
    fmi3FreeFMUState(c, &st);
    fmi3FreeFMUState(c, &copy);
    fmi3Terminate(c);
    fmi3FreeInstance(c);
    return bad;
}

int main(int argc, char **argv)
{
    int cycles = argc > 1 ? atoi(argv[1]) : 100;
    double stop = argc > 2 ? atof(argv[2]) : 1.0;
    int bad = 0;
    fmi2FreeInstance(NULL);
    fmi3FreeInstance(NULL);
    if (fmi2Instantiate("x", fmi2CoSimulation, "wrong", "", NULL, 0, 0) != NULL) bad++;
    for (int i = 0; i < cycles; i++) {
        bad += cycle2(fmi2CoSimulation, stop);
        bad += cycle2(fmi2ModelExchange, stop);
        bad += cycle3(1, stop);
        bad += cycle3(0, stop);
    }
    printf("%s: %d cycles x 4 interfaces, %ld logged messages, %d failed checks\n", GL_MODEL_NAME, cycles, n_messages, bad);
    return bad ? 1 : 0;
}
