// The one error `fadeatlas init` reports to the user as it is: a sentence naming the file, field or
// figure that is wrong, never a stack trace.
export class InitError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'InitError';
  }
}
