/** Paths of the files of a picked folder (an unzipped export), from their `webkitRelativePath`. */

/**
 * The entry name of a file chosen with a folder picker: `webkitRelativePath` without the picked
 * folder's own name (`MyExport/meta/time.csv` → `meta/time.csv`), so that the names are those
 * of the ZIP's entries; a file chosen on its own keeps its name.
 */
export function folderEntryPath(relativePath: string, fileName: string): string {
  if (!relativePath) return fileName;
  const parts = relativePath.split('/');
  return parts.length > 1 ? parts.slice(1).join('/') : relativePath;
}

/** The picked folder's name from a `webkitRelativePath` (the first component), if there is one. */
export function folderNameOf(relativePath: string): string | undefined {
  const parts = relativePath.split('/');
  return parts.length > 1 ? parts[0] : undefined;
}
