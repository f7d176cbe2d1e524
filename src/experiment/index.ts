// The experiment-file package: parse a file into a normalised Experiment (SI units), then
// compile it into pose tracks and timed events for the world. docs/experiment-format.md is
// the format for teachers; docs/experiment.schema.json is generated from schema.ts.

export { ARC_FRAMES, type CompiledExperiment, compileExperiment, lipLocal, lipRadius, lowestPoint, POUR_LIP_CLEARANCE, POUR_LIP_INSET, pourLipAzimuth, rimCentre, type TimedEvent } from './compile';
export { cleanLine, ExperimentError, type ExperimentIssue, formatPath, quote, zodIssues } from './errors';
export { LIMITS } from './limits';
export { DEFAULT_KNOWN_SOLUTIONS, parseExperiment, parseExperimentValue, type ParseOptions } from './load';
export type { ActionBody, ActionSpec, ContainerSpec, ContentsPart, ContentsSpec, DropperSpec, Experiment, FrameSpec, ObjectKind, Pose, RodSpec } from './model';
export { experimentJsonSchema } from './json-schema';
export { ACTION_KINDS, type ActionKind, ExperimentFile } from './schema';
export * as timing from './timing';
export { CircleSegment, EaseSegment, KeyframeSegment, PoseTrack, Segment, ShakeSegment, smoothstep } from './tracks';
