// The one error type the dataset loaders throw: it carries the problems found, so the app's alert
// and the CLI can show each field and reason rather than a bare stack trace.

import { formatProblems } from './formatProblems';
import type { Problem } from './types';

export class ManifestError extends Error {
  readonly problems: Problem[];
  /** The file the problems are about (an object.json, a CSV, ...), when known. */
  readonly file: string | undefined;

  constructor(problems: Problem[], file?: string) {
    super(`${file ? `${file}:\n` : ''}${formatProblems(problems)}`);
    this.name = 'ManifestError';
    this.problems = problems;
    this.file = file;
  }
}
