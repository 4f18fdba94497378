import { describe, expect, it } from 'vitest';
describe('harness', () => { it('runs', () => { expect(1 + 1).toBe(2); }); });
