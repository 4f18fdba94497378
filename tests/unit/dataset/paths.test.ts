// Path safety: which asset paths stay inside the object's folder, and how resolveAssetPath joins
// a folder (URL or file path) with one, refusing unsafe paths even when validation was skipped.

import { describe, expect, it } from 'vitest';
import { ManifestError, isSafeRelativePath, objectFolderOf, relativePathProblem, resolveAssetPath } from '../../../src/dataset';

describe('relativePathProblem', () => {
  it.each([
    'model.glb', 'atlas.png', 'mockups/silk-green-unaged/diffuse.png', 'hsi/detail.raw', 'a..b', '...', '.hidden/x',
    'photos/2006 front.png', 'ünïcode/файл.png',
  ])('accepts %j', (path) => {
    expect(relativePathProblem(path)).toBeNull();
    expect(isSafeRelativePath(path)).toBe(true);
  });

  it.each([
    ['', 'must not be empty'],
    ['..', '".."'], ['../x.png', '".."'], ['a/../../x', '".."'], ['a/..', '".."'],
    ['/etc/passwd', 'not absolute'], ['//evil.example/x.png', '"//host"'],
    ['a\\b.png', 'not "\\"'], ['..\\..\\x', 'not "\\"'],
    ['http://evil.example/x.png', 'scheme "http:"'], ['https://x/y', 'scheme "https:"'], ['HTTPS://x/y', 'scheme "HTTPS:"'],
    ['data:image/png;base64,AAAA', 'scheme "data:"'], ['javascript:alert(1)', 'scheme "javascript:"'],
    ['C:/Windows/x', 'scheme "C:"'], ['file:///etc/passwd', 'scheme "file:"'], ['a/b:c', 'must not contain ":"'],
    ['%2e%2e/x', '"%"'], ['a?x=1', '"?" or "#"'], ['a#frag', '"?" or "#"'],
    ['./a', '"." segments'], ['a/./b', '"." segments'], ['a//b', 'empty segments'], ['a/', 'empty segments'],
    ['a\u0000b', 'control characters'], ['a\nb', 'control characters'], ['x'.repeat(1025), 'at most 1024'],
  ])('refuses %j (%s)', (path, reason) => {
    expect(relativePathProblem(path)).toContain(reason);
    expect(isSafeRelativePath(path)).toBe(false);
  });
});

describe('resolveAssetPath', () => {
  it('joins a folder URL, with or without a trailing slash', () => {
    expect(resolveAssetPath('https://museum.example/datasets/kimono/', 'atlas.png')).toBe('https://museum.example/datasets/kimono/atlas.png');
    expect(resolveAssetPath('https://museum.example/datasets/kimono', 'hsi/detail.hdr')).toBe('https://museum.example/datasets/kimono/hsi/detail.hdr');
  });

  it('joins file paths, relative and absolute, and the current folder', () => {
    expect(resolveAssetPath('public/datasets/dress', 'model.glb')).toBe('public/datasets/dress/model.glb');
    expect(resolveAssetPath('/srv/data/dress/', 'a/b.png')).toBe('/srv/data/dress/a/b.png');
    expect(resolveAssetPath('', 'model.glb')).toBe('model.glb');
    expect(resolveAssetPath('/', 'model.glb')).toBe('/model.glb');
  });

  it('takes an object.json path as its folder, and drops a query or fragment of the base', () => {
    expect(resolveAssetPath('datasets/kimono/object.json', 'atlas.png')).toBe('datasets/kimono/atlas.png');
    expect(resolveAssetPath('object.json', 'atlas.png')).toBe('atlas.png');
    expect(resolveAssetPath('https://h/datasets/kimono/?v=2#x', 'atlas.png')).toBe('https://h/datasets/kimono/atlas.png');
  });

  it('stays inside the folder when the result is parsed as a URL', () => {
    const base = 'https://museum.example/datasets/kimono/';
    for (const rel of ['a.png', 'a..b/c.png', '.x/y', '...']) {
      expect(new URL(resolveAssetPath(base, rel)).href.startsWith(base)).toBe(true);
    }
  });

  it.each(['../../secret.json', '/etc/passwd', 'https://evil.example/x', '//evil.example/x', 'a\\..\\b', 'javascript:alert(1)', '%2e%2e/x', ''])(
    'throws a ManifestError for %j',
    (rel) => {
      expect(() => resolveAssetPath('https://museum.example/datasets/kimono/', rel)).toThrow(ManifestError);
      try {
        resolveAssetPath('datasets/kimono/', rel);
      } catch (e) {
        expect((e as ManifestError).problems[0].message).toMatch(/^unsafe asset path/);
      }
    },
  );
});

describe('objectFolderOf', () => {
  it('keeps everything up to the last slash', () => {
    expect(objectFolderOf('datasets/kimono/object.json')).toBe('datasets/kimono/');
    expect(objectFolderOf('https://h/d/k/object.json?v=1')).toBe('https://h/d/k/');
    expect(objectFolderOf('object.json')).toBe('');
  });
});
