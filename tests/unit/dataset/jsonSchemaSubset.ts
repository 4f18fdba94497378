// A small, independent JSON Schema (draft 2020-12) evaluator for the keywords object.schema.json
// uses, so the tests can check the schema against real manifests without a schema library.
// Unsupported keywords make it throw, so the schema cannot silently use something unchecked.

import type { Json } from './manifestFixtures';

const SUPPORTED = new Set([
  '$schema', '$id', '$ref', '$defs', 'title', 'description', 'type', 'const', 'enum', 'properties', 'required',
  'items', 'minItems', 'maxItems', 'minimum', 'maximum', 'exclusiveMinimum', 'exclusiveMaximum', 'minLength',
  'maxLength', 'pattern', 'oneOf', 'anyOf', 'not', 'if', 'then', 'dependentRequired',
]);

function jsonType(value: unknown): string {
  if (value === null) return 'null';
  if (Array.isArray(value)) return 'array';
  if (typeof value === 'number') return Number.isInteger(value) ? 'integer' : 'number';
  return typeof value;
}

function deepEqual(a: unknown, b: unknown): boolean {
  if (Array.isArray(a) || Array.isArray(b)) {
    return Array.isArray(a) && Array.isArray(b) && a.length === b.length && a.every((x, i) => deepEqual(x, b[i]));
  }
  if (a !== null && b !== null && typeof a === 'object' && typeof b === 'object') {
    const ka = Object.keys(a);
    const kb = Object.keys(b);
    return ka.length === kb.length && ka.every((k) => deepEqual((a as Json)[k], (b as Json)[k]));
  }
  return a === b;
}

export class SchemaEvaluator {
  private readonly patterns = new Map<string, RegExp>();

  constructor(private readonly root: Json) {}

  /** True when `value` is valid against `schema` (the root schema when omitted). */
  valid(value: unknown, schema: Json = this.root): boolean {
    if (schema === true) return true;
    if (schema === false) return false;
    for (const key of Object.keys(schema)) if (!SUPPORTED.has(key)) throw new Error(`unsupported schema keyword ${key}`);
    if (schema.$ref !== undefined) {
      const match = /^#\/\$defs\/(.+)$/.exec(schema.$ref);
      if (!match) throw new Error(`unsupported $ref ${schema.$ref}`);
      if (!this.valid(value, this.root.$defs[match[1]])) return false;
    }
    const type = jsonType(value);
    // JSON has no NaN or Infinity: such a value is no number at all.
    if (typeof value === 'number' && !Number.isFinite(value)) return false;
    if (type === 'undefined' || type === 'function' || type === 'bigint' || type === 'symbol') return false;
    if (schema.type !== undefined) {
      const ok = schema.type === type || (schema.type === 'number' && type === 'integer');
      if (!ok) return false;
    }
    if (schema.const !== undefined && !deepEqual(value, schema.const)) return false;
    if (schema.enum !== undefined && !schema.enum.some((e: unknown) => deepEqual(e, value))) return false;
    if (typeof value === 'number') {
      if (schema.minimum !== undefined && value < schema.minimum) return false;
      if (schema.maximum !== undefined && value > schema.maximum) return false;
      if (schema.exclusiveMinimum !== undefined && value <= schema.exclusiveMinimum) return false;
      if (schema.exclusiveMaximum !== undefined && value >= schema.exclusiveMaximum) return false;
    }
    if (typeof value === 'string') {
      const length = [...value].length;
      if (schema.minLength !== undefined && length < schema.minLength) return false;
      if (schema.maxLength !== undefined && length > schema.maxLength) return false;
      if (schema.pattern !== undefined && !this.regex(schema.pattern).test(value)) return false;
    }
    if (Array.isArray(value)) {
      if (schema.minItems !== undefined && value.length < schema.minItems) return false;
      if (schema.maxItems !== undefined && value.length > schema.maxItems) return false;
      if (schema.items !== undefined) {
        for (let i = 0; i < value.length; i++) if (!this.valid(value[i], schema.items)) return false;
      }
    }
    if (type === 'object') {
      const record = value as Record<string, unknown>;
      const has = (k: string): boolean => Object.prototype.hasOwnProperty.call(record, k);
      for (const key of schema.required ?? []) if (!has(key)) return false;
      for (const [key, sub] of Object.entries(schema.properties ?? {})) {
        if (has(key) && !this.valid(record[key], sub)) return false;
      }
      for (const [key, needs] of Object.entries((schema.dependentRequired ?? {}) as Record<string, string[]>)) {
        if (has(key) && !needs.every(has)) return false;
      }
    }
    if (schema.oneOf !== undefined && schema.oneOf.filter((s: Json) => this.valid(value, s)).length !== 1) return false;
    if (schema.anyOf !== undefined && !schema.anyOf.some((s: Json) => this.valid(value, s))) return false;
    if (schema.not !== undefined && this.valid(value, schema.not)) return false;
    if (schema.if !== undefined && this.valid(value, schema.if) && schema.then !== undefined && !this.valid(value, schema.then)) return false;
    return true;
  }

  private regex(source: string): RegExp {
    let re = this.patterns.get(source);
    if (!re) {
      re = new RegExp(source, 'u');
      this.patterns.set(source, re);
    }
    return re;
  }
}
