// Renders problems as plain text, one per line, for the app's alert element and the CLI. Plain
// text only: the UI sets it with textContent, so field values quoted in messages cannot become markup.

import type { Problem } from './types';

export function formatProblem(problem: Problem): string {
  return `${problem.path}: ${problem.message}`;
}

/** One line per problem, e.g. "regions[0].rule.boxes[0].h[1]: must be within 0..360, got 400". */
export function formatProblems(problems: readonly Problem[], maxLines = 50): string {
  const lines = problems.slice(0, maxLines).map(formatProblem);
  if (problems.length > maxLines) lines.push(`... and ${problems.length - maxLines} more problems`);
  return lines.join('\n');
}
