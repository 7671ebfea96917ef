/* FMI 3.0 wrapper (Model Exchange and Co-Simulation) over the shared instance
 * layer gl_instance.c.  Every entry point checks its instance pointer, its
 * state and its arguments, and reports problems through the logger. */
#include <stdlib.h>
#include <string.h>
#include "fmi3Functions.h"
#include "gl_instance.h"

typedef struct { fmi3InstanceEnvironment env; fmi3LogMessageCallback log; } wrapper3;

#define INST ((gl_instance *)instance)
#define CHECK_INST() do { if (!instance) return fmi3Error; } while (0)
#define PHASE(fn, allowed) do { CHECK_INST(); if (gl_check_phase(INST, fn, (allowed))) return fmi3Error; } while (0)

static void emit3(gl_instance *inst, int status, const char *category, const char *text)
{
    wrapper3 *w = inst->wrapper;
    if (w && w->log) w->log(w->env, (fmi3Status)status, category, text);
}

const char *fmi3GetVersion(void) { return fmi3Version; }

fmi3Status fmi3SetDebugLogging(fmi3Instance instance, fmi3Boolean loggingOn, size_t nCategories,
                               const fmi3String categories[])
{
    CHECK_INST();
    if (nCategories > 0 && !categories) {
        gl_log(INST, GL_S_ERROR, "logStatusError", "fmi3SetDebugLogging: null categories with nCategories = %zu", nCategories);
        return fmi3Error;
    }
    INST->logging_on = loggingOn ? 1 : 0;
    return fmi3OK;
}

static fmi3Instance instantiate(const char *fn, fmi3String name, fmi3String token, gl_iface iface, fmi3Boolean logging,
                                fmi3InstanceEnvironment env, fmi3LogMessageCallback log)
{
    if (!token || strcmp(token, GL_GUID) != 0) {
        if (log) log(env, fmi3Error, "logStatusError", "wrong instantiationToken (expected " GL_GUID ")");
        return NULL;
    }
    wrapper3 *w = calloc(1, sizeof *w);
    if (!w) return NULL;
    w->env = env;
    w->log = log;
    gl_instance *inst = gl_new(name, iface, emit3, w, logging);
    if (!inst) { free(w); return NULL; }
    (void)fn;
    return inst;
}

fmi3Instance fmi3InstantiateModelExchange(fmi3String instanceName, fmi3String instantiationToken,
                                          fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                          fmi3InstanceEnvironment instanceEnvironment, fmi3LogMessageCallback logMessage)
{
    (void)resourcePath; (void)visible;
    return instantiate("fmi3InstantiateModelExchange", instanceName, instantiationToken, GL_IF_ME, loggingOn,
                       instanceEnvironment, logMessage);
}

fmi3Instance fmi3InstantiateCoSimulation(fmi3String instanceName, fmi3String instantiationToken,
                                         fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                         fmi3Boolean eventModeUsed, fmi3Boolean earlyReturnAllowed,
                                         const fmi3ValueReference requiredIntermediateVariables[],
                                         size_t nRequiredIntermediateVariables,
                                         fmi3InstanceEnvironment instanceEnvironment,
                                         fmi3LogMessageCallback logMessage,
                                         fmi3IntermediateUpdateCallback intermediateUpdate)
{
    (void)resourcePath; (void)visible; (void)earlyReturnAllowed; (void)requiredIntermediateVariables;
    (void)nRequiredIntermediateVariables; (void)intermediateUpdate;
    if (eventModeUsed) {
        if (logMessage) logMessage(instanceEnvironment, fmi3Error, "logStatusError",
                                   "fmi3InstantiateCoSimulation: eventModeUsed is not supported (hasEventMode=false)");
        return NULL;
    }
    return instantiate("fmi3InstantiateCoSimulation", instanceName, instantiationToken, GL_IF_CS, loggingOn,
                       instanceEnvironment, logMessage);
}

fmi3Instance fmi3InstantiateScheduledExecution(fmi3String instanceName, fmi3String instantiationToken,
                                               fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                               fmi3InstanceEnvironment instanceEnvironment,
                                               fmi3LogMessageCallback logMessage, fmi3ClockUpdateCallback clockUpdate,
                                               fmi3LockPreemptionCallback lockPreemption,
                                               fmi3UnlockPreemptionCallback unlockPreemption)
{
    (void)instanceName; (void)instantiationToken; (void)resourcePath; (void)visible; (void)loggingOn;
    (void)clockUpdate; (void)lockPreemption; (void)unlockPreemption;
    if (logMessage) logMessage(instanceEnvironment, fmi3Error, "logStatusError",
                               "fmi3InstantiateScheduledExecution: the FMU does not support Scheduled Execution");
    return NULL;
}

void fmi3FreeInstance(fmi3Instance instance)
{
    if (!instance) return;
    free(INST->wrapper);
    gl_free(INST);
}

fmi3Status fmi3EnterInitializationMode(fmi3Instance instance, fmi3Boolean toleranceDefined, fmi3Float64 tolerance,
                                       fmi3Float64 startTime, fmi3Boolean stopTimeDefined, fmi3Float64 stopTime)
{
    CHECK_INST();
    if (gl_setup(INST, "fmi3EnterInitializationMode", toleranceDefined, tolerance, startTime, stopTimeDefined, stopTime))
        return fmi3Error;
    return (fmi3Status)gl_enter_init(INST, "fmi3EnterInitializationMode");
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance instance)
{
    CHECK_INST();
    return (fmi3Status)gl_exit_init(INST, "fmi3ExitInitializationMode");
}

fmi3Status fmi3EnterEventMode(fmi3Instance instance)
{
    PHASE("fmi3EnterEventMode", GL_PH_EVENT | GL_PH_CONTINUOUS);
    if (INST->iface != GL_IF_ME) {
        gl_log(INST, GL_S_ERROR, "logStatusError", "fmi3EnterEventMode: Co-Simulation without event mode");
        return fmi3Error;
    }
    INST->v.phase = GL_PH_EVENT;
    return fmi3OK;
}

fmi3Status fmi3Terminate(fmi3Instance instance)
{
    PHASE("fmi3Terminate", GL_PH_EVENT | GL_PH_CONTINUOUS | GL_PH_STEP | GL_PH_ERROR);
    INST->v.phase = GL_PH_TERMINATED;
    return fmi3OK;
}

fmi3Status fmi3Reset(fmi3Instance instance)
{
    CHECK_INST();
    gl_reset_instance(INST);
    return fmi3OK;
}

static fmi3Status check_args(fmi3Instance instance, const char *fn, const fmi3ValueReference vr[], size_t nvr,
                             const void *values, size_t nValues)
{
    if (gl_check_vrs(INST, fn, vr, nvr, values)) return fmi3Error;
    if (nValues != nvr) {
        gl_log(INST, GL_S_ERROR, "logStatusError", "%s: %zu values for %zu scalar variables", fn, nValues, nvr);
        return fmi3Error;
    }
    return fmi3OK;
}

fmi3Status fmi3GetFloat64(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3Float64 values[],
                          size_t nValues)
{
    PHASE("fmi3GetFloat64", GL_PH_ANY);
    if (check_args(instance, "fmi3GetFloat64", vr, nvr, values, nValues)) return fmi3Error;
    return gl_get_reals(INST, "fmi3GetFloat64", vr, nvr, values) ? fmi3Error : fmi3OK;
}

fmi3Status fmi3SetFloat64(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                          const fmi3Float64 values[], size_t nValues)
{
    CHECK_INST();
    if (check_args(instance, "fmi3SetFloat64", vr, nvr, values, nValues)) return fmi3Error;
    for (size_t i = 0; i < nvr; i++)
        if (gl_set_real(INST, "fmi3SetFloat64", vr[i], values[i])) return fmi3Error;
    return fmi3OK;
}

fmi3Status fmi3GetInt32(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3Int32 values[],
                        size_t nValues)
{
    PHASE("fmi3GetInt32", GL_PH_ANY);
    if (check_args(instance, "fmi3GetInt32", vr, nvr, values, nValues)) return fmi3Error;
    for (size_t i = 0; i < nvr; i++) {
        long v;
        if (gl_get_int(INST, "fmi3GetInt32", vr[i], &v)) return fmi3Error;
        values[i] = (fmi3Int32)v;
    }
    return fmi3OK;
}

fmi3Status fmi3SetInt32(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const fmi3Int32 values[],
                        size_t nValues)
{
    CHECK_INST();
    if (check_args(instance, "fmi3SetInt32", vr, nvr, values, nValues)) return fmi3Error;
    for (size_t i = 0; i < nvr; i++)
        if (gl_set_int(INST, "fmi3SetInt32", vr[i], values[i])) return fmi3Error;
    return fmi3OK;
}

static fmi3Status no_such(fmi3Instance instance, const char *fn, size_t nvr)
{
    CHECK_INST();
    if (nvr == 0) return fmi3OK;
    gl_log(INST, GL_S_ERROR, "logStatusError", "%s: the model has no variables of this type", fn);
    return fmi3Error;
}

/* the types the model has no variables of */
#define NO_GETSET(T, CT)                                                                                           \
    fmi3Status fmi3Get##T(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, CT values[],          \
                          size_t nValues)                                                                          \
    { (void)vr; (void)values; (void)nValues; return no_such(instance, "fmi3Get" #T, nvr); }                        \
    fmi3Status fmi3Set##T(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const CT values[],    \
                          size_t nValues)                                                                          \
    { (void)vr; (void)values; (void)nValues; return no_such(instance, "fmi3Set" #T, nvr); }
NO_GETSET(Float32, fmi3Float32)
NO_GETSET(Int8, fmi3Int8)
NO_GETSET(UInt8, fmi3UInt8)
NO_GETSET(Int16, fmi3Int16)
NO_GETSET(UInt16, fmi3UInt16)
NO_GETSET(UInt32, fmi3UInt32)
NO_GETSET(Int64, fmi3Int64)
NO_GETSET(UInt64, fmi3UInt64)
NO_GETSET(Boolean, fmi3Boolean)
NO_GETSET(String, fmi3String)

fmi3Status fmi3GetBinary(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, size_t valueSizes[],
                         fmi3Binary values[], size_t nValues)
{ (void)vr; (void)valueSizes; (void)values; (void)nValues; return no_such(instance, "fmi3GetBinary", nvr); }
fmi3Status fmi3SetBinary(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const size_t valueSizes[],
                         const fmi3Binary values[], size_t nValues)
{ (void)vr; (void)valueSizes; (void)values; (void)nValues; return no_such(instance, "fmi3SetBinary", nvr); }
fmi3Status fmi3GetClock(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3Clock values[])
{ (void)vr; (void)values; return no_such(instance, "fmi3GetClock", nvr); }
fmi3Status fmi3SetClock(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const fmi3Clock values[])
{ (void)vr; (void)values; return no_such(instance, "fmi3SetClock", nvr); }

static fmi3Status unsupported(fmi3Instance instance, const char *fn)
{
    CHECK_INST();
    gl_log(INST, GL_S_ERROR, "logStatusError", "%s: not supported by this FMU", fn);
    return fmi3Error;
}

fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance instance, fmi3ValueReference valueReference,
                                               size_t *nDependencies)
{ (void)valueReference; (void)nDependencies; return unsupported(instance, "fmi3GetNumberOfVariableDependencies"); }
fmi3Status fmi3GetVariableDependencies(fmi3Instance instance, fmi3ValueReference dependent,
                                       size_t elementIndicesOfDependent[], fmi3ValueReference independents[],
                                       size_t elementIndicesOfIndependents[], fmi3DependencyKind dependencyKinds[],
                                       size_t nDependencies)
{
    (void)dependent; (void)elementIndicesOfDependent; (void)independents; (void)elementIndicesOfIndependents;
    (void)dependencyKinds; (void)nDependencies;
    return unsupported(instance, "fmi3GetVariableDependencies");
}

fmi3Status fmi3GetFMUState(fmi3Instance instance, fmi3FMUState *state)
{
    CHECK_INST();
    return (fmi3Status)gl_fmu_state_get(INST, "fmi3GetFMUState", state);
}

fmi3Status fmi3SetFMUState(fmi3Instance instance, fmi3FMUState state)
{
    CHECK_INST();
    return (fmi3Status)gl_fmu_state_set(INST, "fmi3SetFMUState", state);
}

fmi3Status fmi3FreeFMUState(fmi3Instance instance, fmi3FMUState *state)
{
    CHECK_INST();
    return (fmi3Status)gl_fmu_state_free(INST, "fmi3FreeFMUState", state);
}

fmi3Status fmi3SerializedFMUStateSize(fmi3Instance instance, fmi3FMUState state, size_t *size)
{
    CHECK_INST();
    return (fmi3Status)gl_fmu_state_size(INST, "fmi3SerializedFMUStateSize", state, size);
}

fmi3Status fmi3SerializeFMUState(fmi3Instance instance, fmi3FMUState state, fmi3Byte serializedState[], size_t size)
{
    CHECK_INST();
    return (fmi3Status)gl_fmu_state_serialize(INST, "fmi3SerializeFMUState", state, serializedState, size);
}

fmi3Status fmi3DeserializeFMUState(fmi3Instance instance, const fmi3Byte serializedState[], size_t size,
                                   fmi3FMUState *state)
{
    CHECK_INST();
    return (fmi3Status)gl_fmu_state_deserialize(INST, "fmi3DeserializeFMUState", serializedState, size, state);
}

fmi3Status fmi3GetDirectionalDerivative(fmi3Instance instance, const fmi3ValueReference unknowns[], size_t nUnknowns,
                                        const fmi3ValueReference knowns[], size_t nKnowns, const fmi3Float64 seed[],
                                        size_t nSeed, fmi3Float64 sensitivity[], size_t nSensitivity)
{
    (void)unknowns; (void)nUnknowns; (void)knowns; (void)nKnowns; (void)seed; (void)nSeed; (void)sensitivity;
    (void)nSensitivity;
    return unsupported(instance, "fmi3GetDirectionalDerivative");
}

fmi3Status fmi3GetAdjointDerivative(fmi3Instance instance, const fmi3ValueReference unknowns[], size_t nUnknowns,
                                    const fmi3ValueReference knowns[], size_t nKnowns, const fmi3Float64 seed[],
                                    size_t nSeed, fmi3Float64 sensitivity[], size_t nSensitivity)
{
    (void)unknowns; (void)nUnknowns; (void)knowns; (void)nKnowns; (void)seed; (void)nSeed; (void)sensitivity;
    (void)nSensitivity;
    return unsupported(instance, "fmi3GetAdjointDerivative");
}

fmi3Status fmi3EnterConfigurationMode(fmi3Instance instance) { return unsupported(instance, "fmi3EnterConfigurationMode"); }
fmi3Status fmi3ExitConfigurationMode(fmi3Instance instance) { return unsupported(instance, "fmi3ExitConfigurationMode"); }

fmi3Status fmi3GetIntervalDecimal(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                  fmi3Float64 intervals[], fmi3IntervalQualifier qualifiers[])
{ (void)vr; (void)intervals; (void)qualifiers; return no_such(instance, "fmi3GetIntervalDecimal", nvr); }
fmi3Status fmi3GetIntervalFraction(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                   fmi3UInt64 counters[], fmi3UInt64 resolutions[], fmi3IntervalQualifier qualifiers[])
{ (void)vr; (void)counters; (void)resolutions; (void)qualifiers; return no_such(instance, "fmi3GetIntervalFraction", nvr); }
fmi3Status fmi3GetShiftDecimal(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3Float64 shifts[])
{ (void)vr; (void)shifts; return no_such(instance, "fmi3GetShiftDecimal", nvr); }
fmi3Status fmi3GetShiftFraction(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                fmi3UInt64 counters[], fmi3UInt64 resolutions[])
{ (void)vr; (void)counters; (void)resolutions; return no_such(instance, "fmi3GetShiftFraction", nvr); }
fmi3Status fmi3SetIntervalDecimal(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                  const fmi3Float64 intervals[])
{ (void)vr; (void)intervals; return no_such(instance, "fmi3SetIntervalDecimal", nvr); }
fmi3Status fmi3SetIntervalFraction(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                   const fmi3UInt64 counters[], const fmi3UInt64 resolutions[])
{ (void)vr; (void)counters; (void)resolutions; return no_such(instance, "fmi3SetIntervalFraction", nvr); }
fmi3Status fmi3SetShiftDecimal(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                               const fmi3Float64 shifts[])
{ (void)vr; (void)shifts; return no_such(instance, "fmi3SetShiftDecimal", nvr); }
fmi3Status fmi3SetShiftFraction(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                const fmi3UInt64 counters[], const fmi3UInt64 resolutions[])
{ (void)vr; (void)counters; (void)resolutions; return no_such(instance, "fmi3SetShiftFraction", nvr); }

fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance instance) { return unsupported(instance, "fmi3EvaluateDiscreteStates"); }

fmi3Status fmi3UpdateDiscreteStates(fmi3Instance instance, fmi3Boolean *discreteStatesNeedUpdate,
                                    fmi3Boolean *terminateSimulation, fmi3Boolean *nominalsOfContinuousStatesChanged,
                                    fmi3Boolean *valuesOfContinuousStatesChanged, fmi3Boolean *nextEventTimeDefined,
                                    fmi3Float64 *nextEventTime)
{
    CHECK_INST();
    int changed;
    if (gl_update_discrete(INST, &changed)) return fmi3Error;
    /* every output argument may be NULL (FMI 3.0) */
    if (discreteStatesNeedUpdate) *discreteStatesNeedUpdate = fmi3False;
    if (terminateSimulation) *terminateSimulation = fmi3False;
    if (nominalsOfContinuousStatesChanged) *nominalsOfContinuousStatesChanged = fmi3False;
    if (valuesOfContinuousStatesChanged) *valuesOfContinuousStatesChanged = changed ? fmi3True : fmi3False;
    if (nextEventTimeDefined) *nextEventTimeDefined = fmi3False;
    if (nextEventTime) *nextEventTime = 0.0;
    return fmi3OK;
}

/* ---- Model Exchange ---- */

fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance instance)
{
    PHASE("fmi3EnterContinuousTimeMode", GL_PH_EVENT);
    INST->v.phase = GL_PH_CONTINUOUS;
    return fmi3OK;
}

fmi3Status fmi3CompletedIntegratorStep(fmi3Instance instance, fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi3Boolean *enterEventMode, fmi3Boolean *terminateSimulation)
{
    (void)noSetFMUStatePriorToCurrentPoint;
    CHECK_INST();
    if (!enterEventMode || !terminateSimulation) {
        gl_log(INST, GL_S_ERROR, "logStatusError", "fmi3CompletedIntegratorStep: null pointer argument");
        return fmi3Error;
    }
    int enter = 0;
    if (gl_completed_step(INST, &enter)) return fmi3Error;
    *enterEventMode = enter ? fmi3True : fmi3False;
    *terminateSimulation = fmi3False;
    return fmi3OK;
}

fmi3Status fmi3SetTime(fmi3Instance instance, fmi3Float64 time)
{
    PHASE("fmi3SetTime", GL_PH_EVENT | GL_PH_CONTINUOUS);
    INST->v.s.t = time;
    return fmi3OK;
}

fmi3Status fmi3SetContinuousStates(fmi3Instance instance, const fmi3Float64 x[], size_t nx)
{
    CHECK_INST();
    return (fmi3Status)gl_set_states(INST, "fmi3SetContinuousStates", x, nx);
}

fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance instance, fmi3Float64 derivatives[], size_t nx)
{
    CHECK_INST();
    return (fmi3Status)gl_get_derivatives_me(INST, "fmi3GetContinuousStateDerivatives", derivatives, nx);
}

fmi3Status fmi3GetEventIndicators(fmi3Instance instance, fmi3Float64 eventIndicators[], size_t ni)
{
    CHECK_INST();
    return (fmi3Status)gl_get_indicators_me(INST, "fmi3GetEventIndicators", eventIndicators, ni);
}

fmi3Status fmi3GetContinuousStates(fmi3Instance instance, fmi3Float64 x[], size_t nx)
{
    CHECK_INST();
    return (fmi3Status)gl_get_states(INST, "fmi3GetContinuousStates", x, nx);
}

fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance instance, fmi3Float64 nominals[], size_t nx)
{
    CHECK_INST();
    return (fmi3Status)gl_get_nominals(INST, "fmi3GetNominalsOfContinuousStates", nominals, nx);
}

fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance instance, size_t *n)
{
    CHECK_INST();
    if (!n) { gl_log(INST, GL_S_ERROR, "logStatusError", "fmi3GetNumberOfEventIndicators: null pointer"); return fmi3Error; }
    *n = GL_NEV;
    return fmi3OK;
}

fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance instance, size_t *n)
{
    CHECK_INST();
    if (!n) { gl_log(INST, GL_S_ERROR, "logStatusError", "fmi3GetNumberOfContinuousStates: null pointer"); return fmi3Error; }
    *n = GL_NX;
    return fmi3OK;
}

/* ---- Co-Simulation ---- */

fmi3Status fmi3EnterStepMode(fmi3Instance instance)
{
    PHASE("fmi3EnterStepMode", GL_PH_STEP);
    return fmi3OK;
}

fmi3Status fmi3GetOutputDerivatives(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                    const fmi3Int32 orders[], fmi3Float64 values[], size_t nValues)
{
    (void)vr; (void)orders; (void)values; (void)nValues;
    CHECK_INST();
    if (nvr == 0) return fmi3OK;
    gl_log(INST, GL_S_ERROR, "logStatusError", "fmi3GetOutputDerivatives: not provided (maxOutputDerivativeOrder=0)");
    return fmi3Error;
}

fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 currentCommunicationPoint, fmi3Float64 communicationStepSize,
                      fmi3Boolean noSetFMUStatePriorToCurrentPoint, fmi3Boolean *eventHandlingNeeded,
                      fmi3Boolean *terminateSimulation, fmi3Boolean *earlyReturn, fmi3Float64 *lastSuccessfulTime)
{
    (void)noSetFMUStatePriorToCurrentPoint;
    CHECK_INST();
    if (!eventHandlingNeeded || !terminateSimulation || !earlyReturn || !lastSuccessfulTime) {
        gl_log(INST, GL_S_ERROR, "logStatusError", "fmi3DoStep: null pointer argument");
        return fmi3Error;
    }
    int st = gl_do_step(INST, "fmi3DoStep", currentCommunicationPoint, communicationStepSize);
    *eventHandlingNeeded = fmi3False;
    *terminateSimulation = fmi3False;
    *earlyReturn = fmi3False;
    *lastSuccessfulTime = INST->v.s.t;
    return (fmi3Status)st;
}

fmi3Status fmi3ActivateModelPartition(fmi3Instance instance, fmi3ValueReference clockReference,
                                      fmi3Float64 activationTime)
{
    (void)clockReference; (void)activationTime;
    return unsupported(instance, "fmi3ActivateModelPartition");
}
