/* FMI 3.0 wrapper (Model Exchange and Co-Simulation) over the shared instance
 * layer gl_instance.c.  Every entry point checks its instance pointer and its
 * phase (the table below), then its arguments, and reports problems through
 * the logger. */
#include <stdlib.h>
#include <string.h>
#include "fmi3Functions.h"
#include "gl_instance.h"

typedef struct { fmi3InstanceEnvironment env; fmi3LogMessageCallback log; } wrapper3;

/* The FMI 3.0 state machine (spec 3.2, 4.2 and 5.2): the phases each entry
 * point may be called in, in one table.  Gets are also allowed in
 * Instantiated (they return start values); a set is allowed only before the
 * end of initialization, as every settable variable of these models is fixed
 * or has initial="exact".  Co-Simulation has no event mode (hasEventMode=false). */
#define ALIVE (GL_PH_INSTANTIATED | GL_PH_INIT | GL_PH_EVENT | GL_PH_CONTINUOUS | GL_PH_STEP | GL_PH_TERMINATED | GL_PH_ERROR)
#define RUNNING (GL_PH_INIT | GL_PH_EVENT | GL_PH_CONTINUOUS | GL_PH_STEP | GL_PH_TERMINATED | GL_PH_ERROR)
#define SETTABLE (GL_PH_INSTANTIATED | GL_PH_INIT)
#define ME_VALUES (GL_PH_INIT | GL_PH_EVENT | GL_PH_CONTINUOUS | GL_PH_TERMINATED | GL_PH_ERROR)
#define MASK_fmi3SetDebugLogging ALIVE
#define MASK_fmi3EnterInitializationMode GL_PH_INSTANTIATED
#define MASK_fmi3ExitInitializationMode GL_PH_INIT
#define MASK_fmi3EnterEventMode (GL_PH_EVENT | GL_PH_CONTINUOUS)
#define MASK_fmi3Terminate (GL_PH_EVENT | GL_PH_CONTINUOUS | GL_PH_STEP | GL_PH_ERROR)
#define MASK_fmi3Reset ALIVE
#define MASK_fmi3GetFloat64 ALIVE
#define MASK_fmi3SetFloat64 SETTABLE
#define MASK_fmi3GetInt32 ALIVE
#define MASK_fmi3SetInt32 SETTABLE
#define MASK_NO_GET ALIVE       /* the types the model has no variables of */
#define MASK_NO_SET SETTABLE
#define MASK_UNSUPPORTED ALIVE  /* functions the FMU does not provide: always an error with a message */
#define MASK_fmi3GetFMUState ALIVE
#define MASK_fmi3SetFMUState ALIVE
#define MASK_fmi3FreeFMUState ALIVE
#define MASK_fmi3SerializedFMUStateSize ALIVE
#define MASK_fmi3SerializeFMUState ALIVE
#define MASK_fmi3DeserializeFMUState ALIVE
#define MASK_fmi3UpdateDiscreteStates GL_PH_EVENT
/* Model Exchange */
#define MASK_fmi3EnterContinuousTimeMode GL_PH_EVENT
#define MASK_fmi3CompletedIntegratorStep GL_PH_CONTINUOUS
#define MASK_fmi3SetTime (GL_PH_EVENT | GL_PH_CONTINUOUS)
#define MASK_fmi3SetContinuousStates GL_PH_CONTINUOUS
#define MASK_fmi3GetContinuousStateDerivatives ME_VALUES
#define MASK_fmi3GetEventIndicators ME_VALUES
#define MASK_fmi3GetContinuousStates ME_VALUES
#define MASK_fmi3GetNominalsOfContinuousStates ALIVE
#define MASK_fmi3GetNumberOfEventIndicators ALIVE
#define MASK_fmi3GetNumberOfContinuousStates ALIVE
/* Co-Simulation */
#define MASK_fmi3EnterStepMode GL_PH_STEP
#define MASK_fmi3GetOutputDerivatives (GL_PH_STEP | GL_PH_TERMINATED | GL_PH_ERROR)
#define MASK_fmi3DoStep GL_PH_STEP

/* The first statement of every entry point with an instance: a null instance,
 * or a call outside the phases of the function's row of the table, is an error. */
#define ENTER(mask)                                                                 \
    gl_instance *const inst = (gl_instance *)instance;                              \
    if (!inst) return fmi3Error;                                                    \
    if (!(inst->v.phase & (mask))) return (fmi3Status)gl_wrong_phase(inst, __func__)

static void emit3(gl_instance *inst, int status, const char *category, const char *text)
{
    wrapper3 *w = inst->wrapper;
    if (w && w->log) w->log(w->env, (fmi3Status)status, category, text);
}

const char *fmi3GetVersion(void) { return fmi3Version; }

fmi3Status fmi3SetDebugLogging(fmi3Instance instance, fmi3Boolean loggingOn, size_t nCategories,
                               const fmi3String categories[])
{
    ENTER(MASK_fmi3SetDebugLogging);
    return (fmi3Status)gl_set_logging(inst, __func__, loggingOn, nCategories, categories);
}

static fmi3Instance instantiate(fmi3String name, fmi3String token, gl_iface iface, fmi3Boolean logging,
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
    return inst;
}

fmi3Instance fmi3InstantiateModelExchange(fmi3String instanceName, fmi3String instantiationToken,
                                          fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                          fmi3InstanceEnvironment instanceEnvironment, fmi3LogMessageCallback logMessage)
{
    (void)resourcePath; (void)visible;
    return instantiate(instanceName, instantiationToken, GL_IF_ME, loggingOn, instanceEnvironment, logMessage);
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
    return instantiate(instanceName, instantiationToken, GL_IF_CS, loggingOn, instanceEnvironment, logMessage);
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
    gl_instance *inst = instance;
    if (!inst) return;
    free(inst->wrapper);
    gl_free(inst);
}

fmi3Status fmi3EnterInitializationMode(fmi3Instance instance, fmi3Boolean toleranceDefined, fmi3Float64 tolerance,
                                       fmi3Float64 startTime, fmi3Boolean stopTimeDefined, fmi3Float64 stopTime)
{
    ENTER(MASK_fmi3EnterInitializationMode);
    if (gl_setup(inst, __func__, toleranceDefined, tolerance, startTime, stopTimeDefined, stopTime)) return fmi3Error;
    return (fmi3Status)gl_enter_init(inst);
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance instance)
{
    ENTER(MASK_fmi3ExitInitializationMode);
    return (fmi3Status)gl_exit_init(inst, __func__);
}

fmi3Status fmi3EnterEventMode(fmi3Instance instance)
{
    ENTER(MASK_fmi3EnterEventMode);
    inst->v.phase = GL_PH_EVENT;
    return fmi3OK;
}

fmi3Status fmi3Terminate(fmi3Instance instance)
{
    ENTER(MASK_fmi3Terminate);
    inst->v.phase = GL_PH_TERMINATED;
    return fmi3OK;
}

fmi3Status fmi3Reset(fmi3Instance instance)
{
    ENTER(MASK_fmi3Reset);
    gl_reset_instance(inst);
    return fmi3OK;
}

static fmi3Status check_args(gl_instance *inst, const char *fn, const fmi3ValueReference vr[], size_t nvr,
                             const void *values, size_t nValues)
{
    if (gl_check_vrs(inst, fn, vr, nvr, values)) return fmi3Error;
    if (nValues != nvr) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: %zu values for %zu scalar variables", fn, nValues, nvr);
        return fmi3Error;
    }
    return fmi3OK;
}

fmi3Status fmi3GetFloat64(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3Float64 values[],
                          size_t nValues)
{
    ENTER(MASK_fmi3GetFloat64);
    if (check_args(inst, __func__, vr, nvr, values, nValues)) return fmi3Error;
    return (fmi3Status)gl_get_reals(inst, __func__, vr, nvr, values);
}

fmi3Status fmi3SetFloat64(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                          const fmi3Float64 values[], size_t nValues)
{
    ENTER(MASK_fmi3SetFloat64);
    if (check_args(inst, __func__, vr, nvr, values, nValues)) return fmi3Error;
    for (size_t i = 0; i < nvr; i++)
        if (gl_set_real(inst, __func__, vr[i], values[i])) return fmi3Error;
    return fmi3OK;
}

fmi3Status fmi3GetInt32(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3Int32 values[],
                        size_t nValues)
{
    ENTER(MASK_fmi3GetInt32);
    if (check_args(inst, __func__, vr, nvr, values, nValues)) return fmi3Error;
    for (size_t i = 0; i < nvr; i++) {
        long v;
        if (gl_get_int(inst, __func__, vr[i], &v)) return fmi3Error;
        values[i] = (fmi3Int32)v;
    }
    return fmi3OK;
}

fmi3Status fmi3SetInt32(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const fmi3Int32 values[],
                        size_t nValues)
{
    ENTER(MASK_fmi3SetInt32);
    if (check_args(inst, __func__, vr, nvr, values, nValues)) return fmi3Error;
    for (size_t i = 0; i < nvr; i++)
        if (gl_set_int(inst, __func__, vr[i], values[i])) return fmi3Error;
    return fmi3OK;
}

static fmi3Status no_such(gl_instance *inst, const char *fn, size_t nvr)
{
    if (nvr == 0) return fmi3OK;
    gl_log(inst, GL_S_ERROR, "logStatusError", "%s: the model has no variables of this type", fn);
    return fmi3Error;
}

/* the types the model has no variables of */
#define NO_GETSET(T, CT)                                                                                           \
    fmi3Status fmi3Get##T(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, CT values[],          \
                          size_t nValues)                                                                          \
    { (void)vr; (void)values; (void)nValues; ENTER(MASK_NO_GET); return no_such(inst, __func__, nvr); }            \
    fmi3Status fmi3Set##T(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const CT values[],    \
                          size_t nValues)                                                                          \
    { (void)vr; (void)values; (void)nValues; ENTER(MASK_NO_SET); return no_such(inst, __func__, nvr); }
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
{ (void)vr; (void)valueSizes; (void)values; (void)nValues; ENTER(MASK_NO_GET); return no_such(inst, __func__, nvr); }
fmi3Status fmi3SetBinary(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const size_t valueSizes[],
                         const fmi3Binary values[], size_t nValues)
{ (void)vr; (void)valueSizes; (void)values; (void)nValues; ENTER(MASK_NO_SET); return no_such(inst, __func__, nvr); }
fmi3Status fmi3GetClock(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3Clock values[])
{ (void)vr; (void)values; ENTER(MASK_NO_GET); return no_such(inst, __func__, nvr); }
fmi3Status fmi3SetClock(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const fmi3Clock values[])
{ (void)vr; (void)values; ENTER(MASK_NO_GET); return no_such(inst, __func__, nvr); }

static fmi3Status unsupported(gl_instance *inst, const char *fn)
{
    gl_log(inst, GL_S_ERROR, "logStatusError", "%s: not supported by this FMU", fn);
    return fmi3Error;
}

fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance instance, fmi3ValueReference valueReference,
                                               size_t *nDependencies)
{ (void)valueReference; (void)nDependencies; ENTER(MASK_UNSUPPORTED); return unsupported(inst, __func__); }
fmi3Status fmi3GetVariableDependencies(fmi3Instance instance, fmi3ValueReference dependent,
                                       size_t elementIndicesOfDependent[], fmi3ValueReference independents[],
                                       size_t elementIndicesOfIndependents[], fmi3DependencyKind dependencyKinds[],
                                       size_t nDependencies)
{
    (void)dependent; (void)elementIndicesOfDependent; (void)independents; (void)elementIndicesOfIndependents;
    (void)dependencyKinds; (void)nDependencies;
    ENTER(MASK_UNSUPPORTED);
    return unsupported(inst, __func__);
}

fmi3Status fmi3GetFMUState(fmi3Instance instance, fmi3FMUState *state)
{
    ENTER(MASK_fmi3GetFMUState);
    return (fmi3Status)gl_fmu_state_get(inst, __func__, state);
}

fmi3Status fmi3SetFMUState(fmi3Instance instance, fmi3FMUState state)
{
    ENTER(MASK_fmi3SetFMUState);
    return (fmi3Status)gl_fmu_state_set(inst, __func__, state);
}

fmi3Status fmi3FreeFMUState(fmi3Instance instance, fmi3FMUState *state)
{
    ENTER(MASK_fmi3FreeFMUState);
    return (fmi3Status)gl_fmu_state_free(inst, __func__, state);
}

fmi3Status fmi3SerializedFMUStateSize(fmi3Instance instance, fmi3FMUState state, size_t *size)
{
    ENTER(MASK_fmi3SerializedFMUStateSize);
    return (fmi3Status)gl_fmu_state_size(inst, __func__, state, size);
}

fmi3Status fmi3SerializeFMUState(fmi3Instance instance, fmi3FMUState state, fmi3Byte serializedState[], size_t size)
{
    ENTER(MASK_fmi3SerializeFMUState);
    return (fmi3Status)gl_fmu_state_serialize(inst, __func__, state, serializedState, size);
}

fmi3Status fmi3DeserializeFMUState(fmi3Instance instance, const fmi3Byte serializedState[], size_t size,
                                   fmi3FMUState *state)
{
    ENTER(MASK_fmi3DeserializeFMUState);
    return (fmi3Status)gl_fmu_state_deserialize(inst, __func__, serializedState, size, state);
}

fmi3Status fmi3GetDirectionalDerivative(fmi3Instance instance, const fmi3ValueReference unknowns[], size_t nUnknowns,
                                        const fmi3ValueReference knowns[], size_t nKnowns, const fmi3Float64 seed[],
                                        size_t nSeed, fmi3Float64 sensitivity[], size_t nSensitivity)
{
    (void)unknowns; (void)nUnknowns; (void)knowns; (void)nKnowns; (void)seed; (void)nSeed; (void)sensitivity;
    (void)nSensitivity;
    ENTER(MASK_UNSUPPORTED);
    return unsupported(inst, __func__);
}

fmi3Status fmi3GetAdjointDerivative(fmi3Instance instance, const fmi3ValueReference unknowns[], size_t nUnknowns,
                                    const fmi3ValueReference knowns[], size_t nKnowns, const fmi3Float64 seed[],
                                    size_t nSeed, fmi3Float64 sensitivity[], size_t nSensitivity)
{
    (void)unknowns; (void)nUnknowns; (void)knowns; (void)nKnowns; (void)seed; (void)nSeed; (void)sensitivity;
    (void)nSensitivity;
    ENTER(MASK_UNSUPPORTED);
    return unsupported(inst, __func__);
}

fmi3Status fmi3EnterConfigurationMode(fmi3Instance instance) { ENTER(MASK_UNSUPPORTED); return unsupported(inst, __func__); }
fmi3Status fmi3ExitConfigurationMode(fmi3Instance instance) { ENTER(MASK_UNSUPPORTED); return unsupported(inst, __func__); }

fmi3Status fmi3GetIntervalDecimal(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                  fmi3Float64 intervals[], fmi3IntervalQualifier qualifiers[])
{ (void)vr; (void)intervals; (void)qualifiers; ENTER(MASK_NO_GET); return no_such(inst, __func__, nvr); }
fmi3Status fmi3GetIntervalFraction(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                   fmi3UInt64 counters[], fmi3UInt64 resolutions[], fmi3IntervalQualifier qualifiers[])
{ (void)vr; (void)counters; (void)resolutions; (void)qualifiers; ENTER(MASK_NO_GET); return no_such(inst, __func__, nvr); }
fmi3Status fmi3GetShiftDecimal(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3Float64 shifts[])
{ (void)vr; (void)shifts; ENTER(MASK_NO_GET); return no_such(inst, __func__, nvr); }
fmi3Status fmi3GetShiftFraction(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                fmi3UInt64 counters[], fmi3UInt64 resolutions[])
{ (void)vr; (void)counters; (void)resolutions; ENTER(MASK_NO_GET); return no_such(inst, __func__, nvr); }
fmi3Status fmi3SetIntervalDecimal(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                  const fmi3Float64 intervals[])
{ (void)vr; (void)intervals; ENTER(MASK_NO_GET); return no_such(inst, __func__, nvr); }
fmi3Status fmi3SetIntervalFraction(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                   const fmi3UInt64 counters[], const fmi3UInt64 resolutions[])
{ (void)vr; (void)counters; (void)resolutions; ENTER(MASK_NO_GET); return no_such(inst, __func__, nvr); }
fmi3Status fmi3SetShiftDecimal(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                               const fmi3Float64 shifts[])
{ (void)vr; (void)shifts; ENTER(MASK_NO_GET); return no_such(inst, __func__, nvr); }
fmi3Status fmi3SetShiftFraction(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                const fmi3UInt64 counters[], const fmi3UInt64 resolutions[])
{ (void)vr; (void)counters; (void)resolutions; ENTER(MASK_NO_GET); return no_such(inst, __func__, nvr); }

fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance instance) { ENTER(MASK_UNSUPPORTED); return unsupported(inst, __func__); }

/* a terminal event (a fall) sets terminateSimulation: the importer should stop */
fmi3Status fmi3UpdateDiscreteStates(fmi3Instance instance, fmi3Boolean *discreteStatesNeedUpdate,
                                    fmi3Boolean *terminateSimulation, fmi3Boolean *nominalsOfContinuousStatesChanged,
                                    fmi3Boolean *valuesOfContinuousStatesChanged, fmi3Boolean *nextEventTimeDefined,
                                    fmi3Float64 *nextEventTime)
{
    ENTER(MASK_fmi3UpdateDiscreteStates);
    int changed, terminate;
    if (gl_update_discrete(inst, &changed, &terminate)) return fmi3Error;
    /* every output argument may be NULL (FMI 3.0) */
    if (discreteStatesNeedUpdate) *discreteStatesNeedUpdate = fmi3False;
    if (terminateSimulation) *terminateSimulation = terminate ? fmi3True : fmi3False;
    if (nominalsOfContinuousStatesChanged) *nominalsOfContinuousStatesChanged = fmi3False;
    if (valuesOfContinuousStatesChanged) *valuesOfContinuousStatesChanged = changed ? fmi3True : fmi3False;
    if (nextEventTimeDefined) *nextEventTimeDefined = fmi3False;
    if (nextEventTime) *nextEventTime = 0.0;
    return fmi3OK;
}

/* ---- Model Exchange ---- */

fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance instance)
{
    ENTER(MASK_fmi3EnterContinuousTimeMode);
    inst->v.phase = GL_PH_CONTINUOUS;
    return fmi3OK;
}

fmi3Status fmi3CompletedIntegratorStep(fmi3Instance instance, fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi3Boolean *enterEventMode, fmi3Boolean *terminateSimulation)
{
    (void)noSetFMUStatePriorToCurrentPoint;
    ENTER(MASK_fmi3CompletedIntegratorStep);
    if (!enterEventMode || !terminateSimulation) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: null pointer argument", __func__);
        return fmi3Error;
    }
    int enter = 0;
    if (gl_completed_step(inst, &enter)) return fmi3Error;
    *enterEventMode = enter ? fmi3True : fmi3False;
    *terminateSimulation = fmi3False;  /* a fall is an event: it is signalled in fmi3UpdateDiscreteStates */
    return fmi3OK;
}

fmi3Status fmi3SetTime(fmi3Instance instance, fmi3Float64 time)
{
    ENTER(MASK_fmi3SetTime);
    return (fmi3Status)gl_set_time(inst, __func__, time);
}

fmi3Status fmi3SetContinuousStates(fmi3Instance instance, const fmi3Float64 x[], size_t nx)
{
    ENTER(MASK_fmi3SetContinuousStates);
    return (fmi3Status)gl_set_states(inst, __func__, x, nx);
}

fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance instance, fmi3Float64 derivatives[], size_t nx)
{
    ENTER(MASK_fmi3GetContinuousStateDerivatives);
    return (fmi3Status)gl_get_derivatives_me(inst, __func__, derivatives, nx);
}

fmi3Status fmi3GetEventIndicators(fmi3Instance instance, fmi3Float64 eventIndicators[], size_t ni)
{
    ENTER(MASK_fmi3GetEventIndicators);
    return (fmi3Status)gl_get_indicators_me(inst, __func__, eventIndicators, ni);
}

fmi3Status fmi3GetContinuousStates(fmi3Instance instance, fmi3Float64 x[], size_t nx)
{
    ENTER(MASK_fmi3GetContinuousStates);
    return (fmi3Status)gl_get_states(inst, __func__, x, nx);
}

fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance instance, fmi3Float64 nominals[], size_t nx)
{
    ENTER(MASK_fmi3GetNominalsOfContinuousStates);
    return (fmi3Status)gl_get_nominals(inst, __func__, nominals, nx);
}

static fmi3Status get_count(gl_instance *inst, const char *fn, size_t *n, size_t value)
{
    if (!n) { gl_log(inst, GL_S_ERROR, "logStatusError", "%s: null pointer", fn); return fmi3Error; }
    *n = value;
    return fmi3OK;
}

fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance instance, size_t *n)
{
    ENTER(MASK_fmi3GetNumberOfEventIndicators);
    return get_count(inst, __func__, n, GL_NEV);
}

fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance instance, size_t *n)
{
    ENTER(MASK_fmi3GetNumberOfContinuousStates);
    return get_count(inst, __func__, n, GL_NX);
}

/* ---- Co-Simulation ---- */

fmi3Status fmi3EnterStepMode(fmi3Instance instance)
{
    ENTER(MASK_fmi3EnterStepMode);  /* without event mode the FMU is in step mode after initialization */
    return fmi3OK;
}

fmi3Status fmi3GetOutputDerivatives(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                    const fmi3Int32 orders[], fmi3Float64 values[], size_t nValues)
{
    (void)vr; (void)orders; (void)values; (void)nValues;
    ENTER(MASK_fmi3GetOutputDerivatives);
    if (nvr == 0) return fmi3OK;
    gl_log(inst, GL_S_ERROR, "logStatusError", "%s: not provided (maxOutputDerivativeOrder=0)", __func__);
    return fmi3Error;
}

/* after a terminal event (a fall) terminateSimulation is set; the model is frozen */
fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 currentCommunicationPoint, fmi3Float64 communicationStepSize,
                      fmi3Boolean noSetFMUStatePriorToCurrentPoint, fmi3Boolean *eventHandlingNeeded,
                      fmi3Boolean *terminateSimulation, fmi3Boolean *earlyReturn, fmi3Float64 *lastSuccessfulTime)
{
    (void)noSetFMUStatePriorToCurrentPoint;
    ENTER(MASK_fmi3DoStep);
    if (!eventHandlingNeeded || !terminateSimulation || !earlyReturn || !lastSuccessfulTime) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: null pointer argument", __func__);
        return fmi3Error;
    }
    int terminate = 0;
    int st = gl_do_step(inst, __func__, currentCommunicationPoint, communicationStepSize, &terminate);
    *eventHandlingNeeded = fmi3False;
    *terminateSimulation = terminate ? fmi3True : fmi3False;
    *earlyReturn = fmi3False;
    *lastSuccessfulTime = inst->v.s.t;
    return (fmi3Status)st;
}

fmi3Status fmi3ActivateModelPartition(fmi3Instance instance, fmi3ValueReference clockReference,
                                      fmi3Float64 activationTime)
{
    (void)clockReference; (void)activationTime;
    ENTER(MASK_UNSUPPORTED);
    return unsupported(inst, __func__);
}
