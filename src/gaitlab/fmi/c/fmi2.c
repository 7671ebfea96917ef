/* FMI 2.0 wrapper (Model Exchange and Co-Simulation in one binary) over the
 * shared instance layer gl_instance.c.  Every entry point checks its instance
 * pointer and its phase (the table below), then its arguments, and reports
 * problems through the importer's logger. */
#include <stdlib.h>
#include <string.h>
#include "fmi2Functions.h"
#include "gl_instance.h"

typedef struct { fmi2CallbackFunctions cb; } wrapper2;

/* The FMI 2.0 state machine (spec 3.2.3 for Model Exchange, 4.2.4 for
 * Co-Simulation): the phases each entry point may be called in, in one table.
 * Gets are also allowed in Instantiated (they return start values); a set is
 * allowed only before the end of initialization, as every settable variable
 * of these models is fixed or has initial="exact". */
#define ALIVE (GL_PH_INSTANTIATED | GL_PH_INIT | GL_PH_EVENT | GL_PH_CONTINUOUS | GL_PH_STEP | GL_PH_TERMINATED | GL_PH_ERROR)
#define RUNNING (GL_PH_INIT | GL_PH_EVENT | GL_PH_CONTINUOUS | GL_PH_STEP | GL_PH_TERMINATED | GL_PH_ERROR)
#define MASK_fmi2SetDebugLogging ALIVE
#define MASK_fmi2SetupExperiment GL_PH_INSTANTIATED
#define MASK_fmi2EnterInitializationMode GL_PH_INSTANTIATED
#define MASK_fmi2ExitInitializationMode GL_PH_INIT
#define MASK_fmi2Terminate (GL_PH_EVENT | GL_PH_CONTINUOUS | GL_PH_STEP | GL_PH_ERROR)
#define MASK_fmi2Reset ALIVE
#define MASK_fmi2GetReal ALIVE
#define MASK_fmi2GetInteger ALIVE
#define MASK_fmi2GetBoolean ALIVE
#define MASK_fmi2GetString ALIVE
#define MASK_fmi2SetReal (GL_PH_INSTANTIATED | GL_PH_INIT)
#define MASK_fmi2SetInteger (GL_PH_INSTANTIATED | GL_PH_INIT)
#define MASK_fmi2SetBoolean (GL_PH_INSTANTIATED | GL_PH_INIT)
#define MASK_fmi2SetString (GL_PH_INSTANTIATED | GL_PH_INIT)
#define MASK_fmi2GetFMUstate ALIVE
#define MASK_fmi2SetFMUstate ALIVE
#define MASK_fmi2FreeFMUstate ALIVE
#define MASK_fmi2SerializedFMUstateSize ALIVE
#define MASK_fmi2SerializeFMUstate ALIVE
#define MASK_fmi2DeSerializeFMUstate ALIVE
#define MASK_fmi2GetDirectionalDerivative RUNNING
/* Model Exchange */
#define MASK_fmi2EnterEventMode (GL_PH_EVENT | GL_PH_CONTINUOUS)
#define MASK_fmi2NewDiscreteStates GL_PH_EVENT
#define MASK_fmi2EnterContinuousTimeMode GL_PH_EVENT
#define MASK_fmi2CompletedIntegratorStep GL_PH_CONTINUOUS
#define MASK_fmi2SetTime (GL_PH_EVENT | GL_PH_CONTINUOUS)
#define MASK_fmi2SetContinuousStates GL_PH_CONTINUOUS
#define MASK_fmi2GetDerivatives (GL_PH_INIT | GL_PH_EVENT | GL_PH_CONTINUOUS | GL_PH_TERMINATED | GL_PH_ERROR)
#define MASK_fmi2GetEventIndicators (GL_PH_INIT | GL_PH_EVENT | GL_PH_CONTINUOUS | GL_PH_TERMINATED | GL_PH_ERROR)
#define MASK_fmi2GetContinuousStates (GL_PH_INIT | GL_PH_EVENT | GL_PH_CONTINUOUS | GL_PH_TERMINATED | GL_PH_ERROR)
#define MASK_fmi2GetNominalsOfContinuousStates ALIVE
/* Co-Simulation */
#define MASK_fmi2SetRealInputDerivatives (GL_PH_INSTANTIATED | GL_PH_INIT | GL_PH_STEP)
#define MASK_fmi2GetRealOutputDerivatives (GL_PH_STEP | GL_PH_TERMINATED | GL_PH_ERROR)
#define MASK_fmi2DoStep GL_PH_STEP
#define MASK_fmi2CancelStep GL_PH_STEP
#define MASK_fmi2GetStatus (GL_PH_STEP | GL_PH_TERMINATED | GL_PH_ERROR)
#define MASK_fmi2GetRealStatus (GL_PH_STEP | GL_PH_TERMINATED | GL_PH_ERROR)
#define MASK_fmi2GetIntegerStatus (GL_PH_STEP | GL_PH_TERMINATED | GL_PH_ERROR)
#define MASK_fmi2GetBooleanStatus (GL_PH_STEP | GL_PH_TERMINATED | GL_PH_ERROR)
#define MASK_fmi2GetStringStatus (GL_PH_STEP | GL_PH_TERMINATED | GL_PH_ERROR)

/* The first statement of every entry point with an instance: a null instance,
 * or a call outside the phases of the function's row of the table, is an error. */
#define ENTER(mask)                                                                 \
    gl_instance *const inst = (gl_instance *)c;                                     \
    if (!inst) return fmi2Error;                                                    \
    if (!(inst->v.phase & (mask))) return (fmi2Status)gl_wrong_phase(inst, __func__)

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
    ENTER(MASK_fmi2SetDebugLogging);
    return (fmi2Status)gl_set_logging(inst, __func__, loggingOn, nCategories, categories);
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
    gl_instance *inst = c;
    if (!inst) return;
    free(inst->wrapper);
    gl_free(inst);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    ENTER(MASK_fmi2SetupExperiment);
    return (fmi2Status)gl_setup(inst, __func__, toleranceDefined, tolerance, startTime, stopTimeDefined, stopTime);
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c)
{
    ENTER(MASK_fmi2EnterInitializationMode);
    return (fmi2Status)gl_enter_init(inst);
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    ENTER(MASK_fmi2ExitInitializationMode);
    return (fmi2Status)gl_exit_init(inst, __func__);
}

fmi2Status fmi2Terminate(fmi2Component c)
{
    ENTER(MASK_fmi2Terminate);
    inst->v.phase = GL_PH_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c)
{
    ENTER(MASK_fmi2Reset);
    gl_reset_instance(inst);
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[])
{
    ENTER(MASK_fmi2GetReal);
    if (gl_check_vrs(inst, __func__, vr, nvr, value)) return fmi2Error;
    return (fmi2Status)gl_get_reals(inst, __func__, vr, nvr, value);
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[])
{
    ENTER(MASK_fmi2GetInteger);
    if (gl_check_vrs(inst, __func__, vr, nvr, value)) return fmi2Error;
    for (size_t i = 0; i < nvr; i++) {
        long v;
        if (gl_get_int(inst, __func__, vr[i], &v)) return fmi2Error;
        value[i] = (fmi2Integer)v;
    }
    return fmi2OK;
}

static fmi2Status no_such(gl_instance *inst, const char *fn, const char *type, size_t nvr)
{
    if (nvr == 0) return fmi2OK;
    gl_log(inst, GL_S_ERROR, "logStatusError", "%s: the model has no %s variables", fn, type);
    return fmi2Error;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[])
{ (void)vr; (void)value; ENTER(MASK_fmi2GetBoolean); return no_such(inst, __func__, "Boolean", nvr); }
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[])
{ (void)vr; (void)value; ENTER(MASK_fmi2GetString); return no_such(inst, __func__, "String", nvr); }

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[])
{
    ENTER(MASK_fmi2SetReal);
    if (gl_check_vrs(inst, __func__, vr, nvr, value)) return fmi2Error;
    for (size_t i = 0; i < nvr; i++)
        if (gl_set_real(inst, __func__, vr[i], value[i])) return fmi2Error;
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[])
{
    ENTER(MASK_fmi2SetInteger);
    if (gl_check_vrs(inst, __func__, vr, nvr, value)) return fmi2Error;
    for (size_t i = 0; i < nvr; i++)
        if (gl_set_int(inst, __func__, vr[i], value[i])) return fmi2Error;
    return fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[])
{ (void)vr; (void)value; ENTER(MASK_fmi2SetBoolean); return no_such(inst, __func__, "Boolean", nvr); }
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[])
{ (void)vr; (void)value; ENTER(MASK_fmi2SetString); return no_such(inst, __func__, "String", nvr); }

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *state)
{
    ENTER(MASK_fmi2GetFMUstate);
    return (fmi2Status)gl_fmu_state_get(inst, __func__, state);
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state)
{
    ENTER(MASK_fmi2SetFMUstate);
    return (fmi2Status)gl_fmu_state_set(inst, __func__, state);
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *state)
{
    ENTER(MASK_fmi2FreeFMUstate);
    return (fmi2Status)gl_fmu_state_free(inst, __func__, state);
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, size_t *size)
{
    ENTER(MASK_fmi2SerializedFMUstateSize);
    return (fmi2Status)gl_fmu_state_size(inst, __func__, state, size);
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte serializedState[], size_t size)
{
    ENTER(MASK_fmi2SerializeFMUstate);
    return (fmi2Status)gl_fmu_state_serialize(inst, __func__, state, (unsigned char *)serializedState, size);
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size, fmi2FMUstate *state)
{
    ENTER(MASK_fmi2DeSerializeFMUstate);
    return (fmi2Status)gl_fmu_state_deserialize(inst, __func__, (const unsigned char *)serializedState, size, state);
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[], size_t nUnknown,
                                        const fmi2ValueReference vKnown_ref[], size_t nKnown,
                                        const fmi2Real dvKnown[], fmi2Real dvUnknown[])
{
    (void)vUnknown_ref; (void)nUnknown; (void)vKnown_ref; (void)nKnown; (void)dvKnown; (void)dvUnknown;
    ENTER(MASK_fmi2GetDirectionalDerivative);
    gl_log(inst, GL_S_ERROR, "logStatusError", "%s: not provided (providesDirectionalDerivative=false)", __func__);
    return fmi2Error;
}

/* ---- Model Exchange ---- */

fmi2Status fmi2EnterEventMode(fmi2Component c)
{
    ENTER(MASK_fmi2EnterEventMode);
    inst->v.phase = GL_PH_EVENT;
    return fmi2OK;
}

/* a terminal event (a fall) sets terminateSimulation: the importer should stop */
fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *info)
{
    ENTER(MASK_fmi2NewDiscreteStates);
    if (!info) { gl_log(inst, GL_S_ERROR, "logStatusError", "%s: null eventInfo", __func__); return fmi2Error; }
    int changed, terminate;
    if (gl_update_discrete(inst, &changed, &terminate)) return fmi2Error;
    info->newDiscreteStatesNeeded = fmi2False;
    info->terminateSimulation = terminate ? fmi2True : fmi2False;
    info->nominalsOfContinuousStatesChanged = fmi2False;
    info->valuesOfContinuousStatesChanged = changed ? fmi2True : fmi2False;
    info->nextEventTimeDefined = fmi2False;
    info->nextEventTime = 0.0;
    return fmi2OK;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c)
{
    ENTER(MASK_fmi2EnterContinuousTimeMode);
    inst->v.phase = GL_PH_CONTINUOUS;
    return fmi2OK;
}

fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi2Boolean *enterEventMode, fmi2Boolean *terminateSimulation)
{
    (void)noSetFMUStatePriorToCurrentPoint;
    ENTER(MASK_fmi2CompletedIntegratorStep);
    if (!enterEventMode || !terminateSimulation) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: null pointer argument", __func__);
        return fmi2Error;
    }
    int enter = 0;
    if (gl_completed_step(inst, &enter)) return fmi2Error;
    *enterEventMode = enter ? fmi2True : fmi2False;
    *terminateSimulation = fmi2False;  /* a fall is an event: it is signalled in fmi2NewDiscreteStates */
    return fmi2OK;
}

fmi2Status fmi2SetTime(fmi2Component c, fmi2Real time)
{
    ENTER(MASK_fmi2SetTime);
    return (fmi2Status)gl_set_time(inst, __func__, time);
}

fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx)
{
    ENTER(MASK_fmi2SetContinuousStates);
    return (fmi2Status)gl_set_states(inst, __func__, x, nx);
}

fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real derivatives[], size_t nx)
{
    ENTER(MASK_fmi2GetDerivatives);
    return (fmi2Status)gl_get_derivatives_me(inst, __func__, derivatives, nx);
}

fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real eventIndicators[], size_t ni)
{
    ENTER(MASK_fmi2GetEventIndicators);
    return (fmi2Status)gl_get_indicators_me(inst, __func__, eventIndicators, ni);
}

fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx)
{
    ENTER(MASK_fmi2GetContinuousStates);
    return (fmi2Status)gl_get_states(inst, __func__, x, nx);
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x_nominal[], size_t nx)
{
    ENTER(MASK_fmi2GetNominalsOfContinuousStates);
    return (fmi2Status)gl_get_nominals(inst, __func__, x_nominal, nx);
}

/* ---- Co-Simulation ---- */

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[])
{
    (void)vr; (void)order; (void)value;
    ENTER(MASK_fmi2SetRealInputDerivatives);
    return no_such(inst, __func__, "input", nvr);
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[])
{
    (void)vr; (void)order; (void)value;
    ENTER(MASK_fmi2GetRealOutputDerivatives);
    if (nvr == 0) return fmi2OK;
    gl_log(inst, GL_S_ERROR, "logStatusError", "%s: not provided (maxOutputDerivativeOrder=0)", __func__);
    return fmi2Error;
}

/* After a terminal event (a fall) the model is frozen and the step still
 * completes (fmi2OK: a choice, so that an importer that never asks for
 * fmi2Terminated still gets the frozen values up to its stop time, as before);
 * the fall is signalled by fmi2GetBooleanStatus(fmi2Terminated) = fmi2True and
 * a logEvents message. */
fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    (void)noSetFMUStatePriorToCurrentPoint;
    ENTER(MASK_fmi2DoStep);
    int terminate;
    return (fmi2Status)gl_do_step(inst, __func__, currentCommunicationPoint, communicationStepSize, &terminate);
}

fmi2Status fmi2CancelStep(fmi2Component c)
{
    ENTER(MASK_fmi2CancelStep);
    gl_log(inst, GL_S_ERROR, "logStatusError", "%s: the FMU never returns fmi2Pending", __func__);
    return fmi2Error;
}

static fmi2Status no_status(gl_instance *inst, const char *fn, const void *value)
{
    if (!value) { gl_log(inst, GL_S_ERROR, "logStatusError", "%s: null pointer", fn); return fmi2Error; }
    gl_log(inst, GL_S_DISCARD, "logStatusDiscard", "%s: no asynchronous status (DoStep never returns fmi2Pending)", fn);
    return fmi2Discard;
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value)
{ (void)s; ENTER(MASK_fmi2GetStatus); return no_status(inst, __func__, value); }
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value)
{
    ENTER(MASK_fmi2GetRealStatus);
    if (value && s == fmi2LastSuccessfulTime) { *value = inst->v.s.t; return fmi2OK; }
    return no_status(inst, __func__, value);
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value)
{ (void)s; ENTER(MASK_fmi2GetIntegerStatus); return no_status(inst, __func__, value); }
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value)
{
    ENTER(MASK_fmi2GetBooleanStatus);
    if (value && s == fmi2Terminated) { *value = inst->v.s.terminated ? fmi2True : fmi2False; return fmi2OK; }
    return no_status(inst, __func__, value);
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value)
{ (void)s; ENTER(MASK_fmi2GetStringStatus); return no_status(inst, __func__, value); }
