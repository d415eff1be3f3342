import { defineMessages } from '../i18n.ts';

/** The sessions list (import goes through import.ts). */
export const tSessions = defineMessages(
  {
    title: 'Sessions',
    record: '● Record',
    importFile: 'Import a file…',
    importFolder: 'Import a folder…',
    importFormats: 'Import: Inertial Lab CSV, phyphox export (ZIP, CSV or unzipped folder), Sensor Logger export (ZIP or unzipped folder). Several files of one export can be chosen at once.',
    noSessions: 'No sessions yet. Record one, import a file, or add the example sessions from the home screen.',
    storageUsed: 'Storage used by this site: {used}. Recordings stay on this phone unless you export them.',
    storageUsedOf: 'Storage used by this site: {used} of {quota} allowed. Recordings stay on this phone unless you export them.',
    storagePrivate: 'Recordings stay on this phone unless you export them.',
    rowMeta: '{date} · {duration} · {rate} · {n} samples · {size}',
  },
  {
    title: '数据',
    record: '● 记录',
    importFile: '导入文件…',
    importFolder: '导入文件夹…',
    importFormats: '可导入：本应用的 CSV、phyphox 导出文件（ZIP、CSV 或解压后的文件夹）、Sensor Logger 导出文件（ZIP 或解压后的文件夹）。可以一次选择同一导出中的多个文件。',
    noSessions: '还没有数据。可以记录一组、导入文件，或在首页添加示例数据。',
    storageUsed: '本站已用存储：{used}。除非你导出，记录只保存在这台手机上。',
    storageUsedOf: '本站已用存储：{used}（上限 {quota}）。除非你导出，记录只保存在这台手机上。',
    storagePrivate: '除非你导出，记录只保存在这台手机上。',
    rowMeta: '{date} · {duration} · {rate} · {n} 个样本 · {size}',
  },
);
