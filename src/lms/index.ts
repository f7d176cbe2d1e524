// Learning platforms: cmi5/xAPI (Cmi5Client over an Outbox that retries with backoff
// and deduplicates by statement id) and SCORM 1.2 (Scorm12Adapter). See docs/lms.md.
export { AU_STATE_ID, type AuState, Cmi5Client, type Cmi5Options, fetchAuthToken, type ResultsSent } from './cmi5-client';
export { type FetchLike, fetchAdapter, HttpError, xapiClient, xapiDocuments } from './http';
export { interactionDetail } from './interactions';
export { DEFAULT_LAUNCH_DATA, LAUNCH_DATA_STATE_ID, LaunchData, LEARNER_PREFS_PROFILE_ID, LearnerPreferences, type LaunchMode, type MoveOn, movedOn, preferredLanguage, readLaunchData } from './launch-data';
export { Actor, type Cmi5Launch, isCmi5Launch, LAUNCH_PARAMS, LaunchError, parseCmi5Launch, stripLaunchParams, withoutLaunchParams } from './launch';
export { Outbox, type OutboxOptions, type OutboxStatus, REJECT_STATUSES, type XapiStatement } from './outbox';
export { isoDuration, MASTERY_EXT, PROGRESS_EXT, questionObject, SESSION_EXT, statement, UNKNOWNS_EXT, uuid, VERBS, type VerbName } from './statements';
export { IndexedDbOutboxStore, MemoryOutboxStore, type OutboxStore, type StoredStatement, validStored } from './stores';
export { findScorm12Api, type Scorm12Api, Scorm12Adapter, type Scorm12Mode, SUSPEND_MAX, scormTime } from './scorm12-adapter';
