/* FMI 2.0 wrapper (Model Exchange and Co-Simulation in one binary) over the
 * shared instance layer gl_instance.c.  Every entry point checks its instance
 * pointer, its state and its arguments, and reports problems through the
 * importer's logger. */
#include <stdlib.h>
#include <string.h>
#include "fmi2Functions.h"
#include "gl_instance.h"

typedef struct { fmi2CallbackFunctions cb; } wrapper2;

#define INST ((gl_instance *)c)
#define CHECK_INST(fn) do { if (!c) return fmi2Error; } while (0)
#define PHASE(fn, allowed) do { CHECK_INST(fn); if (gl_check_phase(INST, fn, (allowed))) return fmi2Error; } while (0)

static void emit2(gl_instance *inst, int status, const char *category, const char *text)
{
    wrapper2 *w = inst->wrapper;
    char esc[1024];
    size_t j = 0;
    if (!w || !w->cb.logger) return;
    for (size_t i = 0; text[i] && j + 2 < sizeof esc; i++) {  /* the logger is printf-like */
        if (text[i] == '%') esc[j++] = '%';
        esc[j++] = text[i];
    }
    esc[j] = 0;
    w->cb.logger(w->cb.componentEnvironment, inst->name, (fmi2Status)status, category, esc);
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories, const fmi2String categories[])
{
    CHECK_INST("fmi2SetDebugLogging");
    if (nCategories > 0 && !categories) {
        gl_log(INST, GL_S_ERROR, "logStatusError", "fmi2SetDebugLogging: null categories with nCategories = %zu", nCategories);
        return fmi2Error;
    }
    INST->logging_on = loggingOn ? 1 : 0;
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn)
{
    (void)fmuResourceLocation; (void)visible;
    if (!functions || !functions->logger) return NULL;
    const char *name = instanceName ? instanceName : "";
    if (!fmuGUID || strcmp(fmuGUID, GL_GUID) != 0) {
        functions->logger(functions->componentEnvironment, name, fmi2Error, "logStatusError",
                          "fmi2Instantiate: wrong GUID (expected " GL_GUID ")");
        return NULL;
    }
    if (fmuType != fmi2ModelExchange && fmuType != fmi2CoSimulation) {
        functions->logger(functions->componentEnvironment, name, fmi2Error, "logStatusError",
                          "fmi2Instantiate: unknown fmuType");
        return NULL;
    }
    wrapper2 *w = calloc(1, sizeof *w);
    if (!w) return NULL;
    w->cb = *functions;
    gl_instance *inst = gl_new(name, fmuType == fmi2ModelExchange ? GL_IF_ME : GL_IF_CS, emit2, w, loggingOn);
    if (!inst) { free(w); return NULL; }
    return inst;
}

void fmi2FreeInstance(fmi2Component c)
{
    if (!c) return;
    free(INST->wrapper);
    gl_free(INST);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    CHECK_INST("fmi2SetupExperiment");
    return (fmi2Status)gl_setup(INST, "fmi2SetupExperiment", toleranceDefined, tolerance, startTime, stopTimeDefined,
                                stopTime);
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c)
{
    CHECK_INST("fmi2EnterInitializationMode");
    return (fmi2Status)gl_enter_init(INST, "fmi2EnterInitializationMode");
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    CHECK_INST("fmi2ExitInitializationMode");
    return (fmi2Status)gl_exit_init(INST, "fmi2ExitInitializationMode");
}

fmi2Status fmi2Terminate(fmi2Component c)
{
    PHASE("fmi2Terminate", GL_PH_EVENT | GL_PH_CONTINUOUS | GL_PH_STEP | GL_PH_ERROR);
    INST->v.phase = GL_PH_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c)
{
    CHECK_INST("fmi2Reset");
    gl_reset_instance(INST);
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[])
{
    PHASE("fmi2GetReal", GL_PH_ANY);
    if (gl_check_vrs(INST, "fmi2GetReal", vr, nvr, value)) return fmi2Error;
    return gl_get_reals(INST, "fmi2GetReal", vr, nvr, value) ? fmi2Error : fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[])
{
    PHASE("fmi2GetInteger", GL_PH_ANY);
    if (gl_check_vrs(INST, "fmi2GetInteger", vr, nvr, value)) return fmi2Error;
    for (size_t i = 0; i < nvr; i++) {
        long v;
        if (gl_get_int(INST, "fmi2GetInteger", vr[i], &v)) return fmi2Error;
        value[i] = (fmi2Integer)v;
    }
    return fmi2OK;
}

static fmi2Status no_such(fmi2Component c, const char *fn, const char *type, size_t nvr)
{
    CHECK_INST(fn);
    if (nvr == 0) return fmi2OK;
    gl_log(INST, GL_S_ERROR, "logStatusError", "%s: the model has no %s variables", fn, type);
    return fmi2Error;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[])
{ (void)vr; (void)value; return no_such(c, "fmi2GetBoolean", "Boolean", nvr); }
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[])
{ (void)vr; (void)value; return no_such(c, "fmi2GetString", "String", nvr); }

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[])
{
    CHECK_INST("fmi2SetReal");
    if (gl_check_vrs(INST, "fmi2SetReal", vr, nvr, value)) return fmi2Error;
    for (size_t i = 0; i < nvr; i++)
        if (gl_set_real(INST, "fmi2SetReal", vr[i], value[i])) return fmi2Error;
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[])
{
    CHECK_INST("fmi2SetInteger");
    if (gl_check_vrs(INST, "fmi2SetInteger", vr, nvr, value)) return fmi2Error;
    for (size_t i = 0; i < nvr; i++)
        if (gl_set_int(INST, "fmi2SetInteger", vr[i], value[i])) return fmi2Error;
    return fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[])
{ (void)vr; (void)value; return no_such(c, "fmi2SetBoolean", "Boolean", nvr); }
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[])
{ (void)vr; (void)value; return no_such(c, "fmi2SetString", "String", nvr); }

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *state)
{
    CHECK_INST("fmi2GetFMUstate");
    return (fmi2Status)gl_fmu_state_get(INST, "fmi2GetFMUstate", state);
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state)
{
    CHECK_INST("fmi2SetFMUstate");
    return (fmi2Status)gl_fmu_state_set(INST, "fmi2SetFMUstate", state);
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *state)
{
    CHECK_INST("fmi2FreeFMUstate");
    return (fmi2Status)gl_fmu_state_free(INST, "fmi2FreeFMUstate", state);
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, size_t *size)
{
    CHECK_INST("fmi2SerializedFMUstateSize");
    return (fmi2Status)gl_fmu_state_size(INST, "fmi2SerializedFMUstateSize", state, size);
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte serializedState[], size_t size)
{
    CHECK_INST("fmi2SerializeFMUstate");
    return (fmi2Status)gl_fmu_state_serialize(INST, "fmi2SerializeFMUstate", state, (unsigned char *)serializedState,
                                              size);
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size, fmi2FMUstate *state)
{
    CHECK_INST("fmi2DeSerializeFMUstate");
    return (fmi2Status)gl_fmu_state_deserialize(INST, "fmi2DeSerializeFMUstate",
                                                (const unsigned char *)serializedState, size, state);
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[], size_t nUnknown,
                                        const fmi2ValueReference vKnown_ref[], size_t nKnown,
                                        const fmi2Real dvKnown[], fmi2Real dvUnknown[])
{
    (void)vUnknown_ref; (void)nUnknown; (void)vKnown_ref; (void)nKnown; (void)dvKnown; (void)dvUnknown;
    CHECK_INST("fmi2GetDirectionalDerivative");
    gl_log(INST, GL_S_ERROR, "logStatusError", "fmi2GetDirectionalDerivative: not provided "
           "(providesDirectionalDerivative=false)");
    return fmi2Error;
}

/* ---- Model Exchange ---- */

fmi2Status fmi2EnterEventMode(fmi2Component c)
{
    PHASE("fmi2EnterEventMode", GL_PH_EVENT | GL_PH_CONTINUOUS);
    INST->v.phase = GL_PH_EVENT;
    return fmi2OK;
}

fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *info)
{
    CHECK_INST("fmi2NewDiscreteStates");
    if (!info) { gl_log(INST, GL_S_ERROR, "logStatusError", "fmi2NewDiscreteStates: null eventInfo"); return fmi2Error; }
    int changed;
    if (gl_update_discrete(INST, &changed)) return fmi2Error;
    info->newDiscreteStatesNeeded = fmi2False;
    info->terminateSimulation = fmi2False;
    info->nominalsOfContinuousStatesChanged = fmi2False;
    info->valuesOfContinuousStatesChanged = changed ? fmi2True : fmi2False;
    info->nextEventTimeDefined = fmi2False;
    info->nextEventTime = 0.0;
    return fmi2OK;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c)
{
    PHASE("fmi2EnterContinuousTimeMode", GL_PH_EVENT);
    INST->v.phase = GL_PH_CONTINUOUS;
    return fmi2OK;
}

fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi2Boolean *enterEventMode, fmi2Boolean *terminateSimulation)
{
    (void)noSetFMUStatePriorToCurrentPoint;
    CHECK_INST("fmi2CompletedIntegratorStep");
    if (!enterEventMode || !terminateSimulation) {
        gl_log(INST, GL_S_ERROR, "logStatusError", "fmi2CompletedIntegratorStep: null pointer argument");
        return fmi2Error;
    }
    int enter = 0;
    if (gl_completed_step(INST, &enter)) return fmi2Error;
    *enterEventMode = enter ? fmi2True : fmi2False;
    *terminateSimulation = fmi2False;
    return fmi2OK;
}

fmi2Status fmi2SetTime(fmi2Component c, fmi2Real time)
{
    PHASE("fmi2SetTime", GL_PH_EVENT | GL_PH_CONTINUOUS);
    INST->v.s.t = time;
    return fmi2OK;
}

fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx)
{
    CHECK_INST("fmi2SetContinuousStates");
    return (fmi2Status)gl_set_states(INST, "fmi2SetContinuousStates", x, nx);
}

fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real derivatives[], size_t nx)
{
    CHECK_INST("fmi2GetDerivatives");
    return (fmi2Status)gl_get_derivatives_me(INST, "fmi2GetDerivatives", derivatives, nx);
}

fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real eventIndicators[], size_t ni)
{
    CHECK_INST("fmi2GetEventIndicators");
    return (fmi2Status)gl_get_indicators_me(INST, "fmi2GetEventIndicators", eventIndicators, ni);
}

fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx)
{
    CHECK_INST("fmi2GetContinuousStates");
    return (fmi2Status)gl_get_states(INST, "fmi2GetContinuousStates", x, nx);
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x_nominal[], size_t nx)
{
    CHECK_INST("fmi2GetNominalsOfContinuousStates");
    return (fmi2Status)gl_get_nominals(INST, "fmi2GetNominalsOfContinuousStates", x_nominal, nx);
}

/* ---- Co-Simulation ---- */

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[])
{
    (void)vr; (void)order; (void)value;
    return no_such(c, "fmi2SetRealInputDerivatives", "input", nvr);
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[])
{
    (void)vr; (void)order; (void)value;
    CHECK_INST("fmi2GetRealOutputDerivatives");
    if (nvr == 0) return fmi2OK;
    gl_log(INST, GL_S_ERROR, "logStatusError", "fmi2GetRealOutputDerivatives: not provided (maxOutputDerivativeOrder=0)");
    return fmi2Error;
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    (void)noSetFMUStatePriorToCurrentPoint;
    CHECK_INST("fmi2DoStep");
    return (fmi2Status)gl_do_step(INST, "fmi2DoStep", currentCommunicationPoint, communicationStepSize);
}

fmi2Status fmi2CancelStep(fmi2Component c)
{
    CHECK_INST("fmi2CancelStep");
    gl_log(INST, GL_S_ERROR, "logStatusError", "fmi2CancelStep: the FMU never returns fmi2Pending");
    return fmi2Error;
}

static fmi2Status no_status(fmi2Component c, const char *fn, const void *value)
{
    CHECK_INST(fn);
    if (!value) { gl_log(INST, GL_S_ERROR, "logStatusError", "%s: null pointer", fn); return fmi2Error; }
    gl_log(INST, GL_S_DISCARD, "logStatusDiscard", "%s: no asynchronous status (DoStep never returns fmi2Pending)", fn);
    return fmi2Discard;
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value)
{ (void)s; return no_status(c, "fmi2GetStatus", value); }
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value)
{
    CHECK_INST("fmi2GetRealStatus");
    if (!value) { gl_log(INST, GL_S_ERROR, "logStatusError", "fmi2GetRealStatus: null pointer"); return fmi2Error; }
    if (s == fmi2LastSuccessfulTime) { *value = INST->v.s.t; return fmi2OK; }
    return no_status(c, "fmi2GetRealStatus", value);
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value)
{ (void)s; return no_status(c, "fmi2GetIntegerStatus", value); }
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value)
{
    CHECK_INST("fmi2GetBooleanStatus");
    if (!value) { gl_log(INST, GL_S_ERROR, "logStatusError", "fmi2GetBooleanStatus: null pointer"); return fmi2Error; }
    if (s == fmi2Terminated) { *value = fmi2False; return fmi2OK; }
    return no_status(c, "fmi2GetBooleanStatus", value);
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value)
{ (void)s; return no_status(c, "fmi2GetStringStatus", value); }
