// Learning platforms (issue 6): cmi5/xAPI (Cmi5Client over an Outbox that retries with backoff
// and deduplicates by statement id) and SCORM 1.2 (Scorm12Adapter). See docs/lms.md.
export { Cmi5Client, type Cmi5Options, fetchAuthToken } from './Cmi5Client';
export { type FetchLike, fetchAdapter, HttpError, xapiClient } from './http';
export { Actor, type Cmi5Launch, isCmi5Launch, LAUNCH_PARAMS, LaunchError, parseCmi5Launch, stripLaunchParams, withoutLaunchParams } from './launch';
export { Outbox, type OutboxOptions, type OutboxStatus, type XapiStatement } from './Outbox';
export { isoDuration, PROGRESS_EXT, questionObject, statement, uuid, VERBS, type VerbName } from './statements';
export { IndexedDbOutboxStore, MemoryOutboxStore, type OutboxStore, type StoredStatement, validStored } from './stores';
export { findScorm12Api, type Scorm12Api, Scorm12Adapter, scormTime } from './Scorm12Adapter';
