import { folderEntryPath } from '../core/import/folder-paths.ts';

/** What to import: one file (a ZIP or CSV), or the files of one unzipped export (`folder` = its name). */
export interface ImportRequest {
  files: File[];
  folder?: string;
  /**
   * Each file's entry path in the export (`meta/time.csv`), from its `webkitRelativePath`, which
   * does not survive postMessage to a nested worker (structured clone keeps a File's name, type
   * and bytes only): `withEntryPaths` fills it in before the request is posted.
   */
  paths?: string[];
}

/** The request with each file's entry path, taken where `webkitRelativePath` is still known. */
export function withEntryPaths(req: ImportRequest): ImportRequest {
  if (req.folder === undefined || req.paths) return req; // a file, or paths already taken
  return { ...req, paths: req.files.map((f) => folderEntryPath(f.webkitRelativePath, f.name)) };
}
