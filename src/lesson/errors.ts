// Errors from loading a lesson: the experiment format's error with the same
// `file: path: message` lines, one per problem, so tools treat both alike.

import { ExperimentError, type ExperimentIssue } from '../experiment/index';

export class LessonError extends ExperimentError {
  constructor(file: string, issues: readonly ExperimentIssue[]) {
    super(file, issues);
    this.name = 'LessonError';
  }
}

/** A saved lesson state that cannot be restored (corrupt or from another lesson). */
export class LessonStateError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'LessonStateError';
  }
}
