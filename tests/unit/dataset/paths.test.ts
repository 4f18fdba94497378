// Path safety: which asset paths stay inside the object's folder, and how resolveAssetPath joins
// a folder (URL or file path) with one, refusing unsafe paths even when validation was skipped.

import { describe, expect, it } from 'vitest';
import {
  ManifestError, gltfUriPath, gltfUriProblems, isInsideFolder, isSafeRelativePath, objectFolderOf, relativePathProblem, resolveAssetPath,
  resolveInsideFolder,
} from '../../../src/dataset';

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
    // A URL parser trims leading and trailing spaces: " ../escape" would climb a level (issue #17).
    [' ../escape/atlas.png', 'whitespace'], ['atlas.png ', 'whitespace'], ['\u00a0../x', 'whitespace'], ['a/ ../b', 'whitespace'],
    ['a/b\u2028', 'whitespace'], ['\ufeff../x', 'whitespace'], ['\t../x', 'control characters'],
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

describe('the path rule after resolution (resolveInsideFolder, isInsideFolder)', () => {
  const base = 'https://museum.example/datasets/kimono/';

  it('resolves safe paths inside the folder, whatever the base carries', () => {
    expect(resolveInsideFolder(base, 'a/b.png').href).toBe(`${base}a/b.png`);
    expect(resolveInsideFolder('https://museum.example/datasets/kimono/?v=1#x', 'photos/2006 front.png').href).toBe(`${base}photos/2006%20front.png`);
    expect(resolveInsideFolder(new URL('http://127.0.0.1:5173/__dropped__/3/'), 'x.bin').href).toBe('http://127.0.0.1:5173/__dropped__/3/x.bin');
  });

  it.each([' ../escape/atlas.png', '../secret.bin', '/secret.bin', '//evil.example/x', 'https://evil.example/x', 'a/../../b', '%2e%2e/x', 'a\\..\\..\\x'])(
    'refuses %j with a ManifestError naming the field',
    (rel) => {
      let error: unknown;
      try {
        resolveInsideFolder(base, rel, 'model.atlas.path');
      } catch (e) {
        error = e;
      }
      expect(error).toBeInstanceOf(ManifestError);
      expect((error as ManifestError).problems[0].path).toBe('model.atlas.path');
    },
  );

  it('compares URLs as the browser resolves them, not as written', () => {
    // Independent of our rule: the WHATWG parser itself trims the space and climbs a level.
    expect(new URL(' ../escape/atlas.png', base).href).toBe('https://museum.example/datasets/escape/atlas.png');
    expect(isInsideFolder(base, new URL(' ../escape/atlas.png', base).href)).toBe(false);
    expect(isInsideFolder(base, `${base}a.png`)).toBe(true);
    expect(isInsideFolder(base, base)).toBe(false); // the folder itself is no file
    expect(isInsideFolder(base, `${base}a.png?x=1`)).toBe(false);
    expect(isInsideFolder(base, 'https://museum.example/datasets/kimono-evil/a.png')).toBe(false);
    expect(isInsideFolder(base, 'https://museum.example.evil/datasets/kimono/a.png')).toBe(false);
    expect(isInsideFolder(base, 'not a url')).toBe(false);
  });

  it('resolveAssetPath refuses nothing new for file-path bases and stays inside URL bases', () => {
    expect(resolveAssetPath('/srv/data/dress', 'a b.png')).toBe('/srv/data/dress/a b.png');
    expect(() => resolveAssetPath(base, ' ../x.png')).toThrow(ManifestError);
  });
});

describe('the path rule on a glTF\'s own URIs (gltfUriProblems, gltfUriPath)', () => {
  it('accepts relative URIs (percent-decoded, as RFC 3986 references) and embedded data: URIs', () => {
    expect(gltfUriPath('model.bin')).toEqual({ path: 'model.bin' });
    expect(gltfUriPath('tex/my%20file.png')).toEqual({ path: 'tex/my file.png' });
    // One leading './' is the same file (the Khronos SheenChair names its images so); other '.' segments are not.
    expect(gltfUriPath('./chair_label.png')).toEqual({ path: 'chair_label.png' });
    expect(gltfUriPath('./tex/a%20b.png')).toEqual({ path: 'tex/a b.png' });
    expect(gltfUriPath('././x.png')).toEqual({ problem: expect.stringContaining('"." segments') });
    expect(gltfUriPath('tex/./x.png')).toEqual({ problem: expect.stringContaining('"." segments') });
    expect(gltfUriPath('./../x.png')).toEqual({ problem: expect.stringContaining('".."') });
    expect(gltfUriProblems({
      buffers: [{ uri: 'model.bin' }, { byteLength: 4 }, { uri: 'data:application/octet-stream;base64,AAAA' }],
      images: [{ uri: 'tex/a%20b.png' }, { bufferView: 0, mimeType: 'image/png' }],
    })).toEqual([]);
  });

  it.each([
    ['../../../secret.bin', 'buffers[0].uri', '".."'],
    ['/dev/zero', 'buffers[0].uri', 'absolute'],
    ['file:///etc/passwd', 'buffers[0].uri', 'scheme "file:"'],
    ['https://evil.example/x.bin', 'buffers[0].uri', 'scheme "https:"'],
    ['%2e%2e/secret.bin', 'buffers[0].uri', '".."'],
    ['a/..%2f..%2fsecret.bin', 'buffers[0].uri', '".."'],
    ['%20../x.bin', 'buffers[0].uri', 'whitespace'],
    [' ../x.bin', 'buffers[0].uri', 'whitespace'],
    ['%zz.bin', 'buffers[0].uri', 'malformed'],
    ['x%00.bin', 'buffers[0].uri', 'control'],
  ])('refuses buffer URI %j at %s (%s)', (uri, path, reason) => {
    const problems = gltfUriProblems({ buffers: [{ uri, byteLength: 4 }] });
    expect(problems).toHaveLength(1);
    expect(problems[0].path).toBe(path);
    expect(problems[0].message).toContain(reason);
  });

  it('checks image URIs too, and refuses non-string URIs', () => {
    const problems = gltfUriProblems({ images: [{ uri: 'ok.png' }, { uri: '../x.png' }, { uri: 7 }] });
    expect(problems.map((p) => p.path)).toEqual(['images[1].uri', 'images[2].uri']);
  });
});
