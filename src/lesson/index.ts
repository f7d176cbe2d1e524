// Lessons: the file format (schema.ts, load.ts), completion checks (checks.ts) over a
// LabObservation (observation.ts, lab-tracker.ts), the LessonPlayer model, the lab Notebook,
// hidden unknowns (unknowns.ts) and the headless play-through (play-through.ts). Pure TS, no DOM.

export { type CheckResult, evaluateCheck } from './checks';
export { LessonError, LessonStateError } from './errors';
export { LabTracker, type LabTrackerOptions } from './lab-tracker';
export { type AnswerRecord, LessonPlayer, type LessonStatus, type PlayerEvent, type PlayerListener, type PlayerOptions, type PlayerSnapshot, type PlayerState, parseNumber } from './lesson-player';
export { type Lesson, lessonExperiment, parseLesson, parseLessonValue } from './load';
export { type CurvePoint, equivalencePoint, Notebook, type NotebookEntry, type NotebookKind } from './notebook';
export type { ContainerObservation, LabEvents, LabObservation, LabReportLike } from './observation';
export { type PlayThroughOptions, type PlayThroughResult, playThrough } from './play-through';
export { type CheckData, LANGS, type Lang, LessonFile, type LessonFileData, type LocalizedText, type QuestionData, type StepData, type UnknownData } from './schema';
export { drawUnknown, drawUnknowns, hash32, mulberry32 } from './unknowns';
export { autosave, clearProgress, IndexedDbKV, type KeyValueStore, MemoryKV, type Restored, restoreProgress } from './autosave';
export { LessonSession, SAMPLE_EVERY_S, type SessionSource, sampleEvery } from './lesson-session';
export { lessonLayout, lessonModel, lessonScript } from './lesson-bench';
export { lessonJsonSchema } from './json-schema';
