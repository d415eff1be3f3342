import { defineMessages } from '../i18n.ts';

/** The paper's experiments as example sessions (sessions screen, home card). */
export const tPaperExamples = defineMessages(
  {
    heading: 'The paper’s experiments (Niu et al. 2015, iPhone 4)',
    intro: 'For the lecture: the four experiments as the paper ran them, with the paper’s iPhone 4 at the Wuhan lab’s latitude, 100 Hz. Each one is generated on this phone the first time you open it and then stored like a recording.',
    facts: '{duration} · {n} samples · about {size}',
    open: 'Open (generate it now)',
    openIn: 'Open in the experiment',
    details: 'Session details',
    stored: 'Stored on this phone.',
    generating: 'Generating and storing… {pct} %',
    progressLabel: 'generating {title}',
    cancel: 'Cancel',
    stopped: 'Stopped; nothing of this example was kept.',
    leaveStops: 'Leaving this screen stops the generation.',
    homeCard: 'The paper’s four experiments as examples',
    homeCardText: 'Niu et al. 2015 with its iPhone 4: 8 h Allan test, six positions of 7 min, leveling at 10°/20°/30°, the 2-min drift test. Open them in Sessions.',
    shortHeading: 'Your sessions and the short examples',
  },
  {
    heading: '论文中的实验（Niu 等 2015，iPhone 4）',
    intro: '供课堂讲解：按论文的做法进行的四个实验，使用论文中的 iPhone 4，位于武汉实验室的纬度，100 Hz。每个示例在你第一次打开时于这台手机上生成，之后像一次记录一样保存。',
    facts: '{duration} · {n} 个样本 · 约 {size}',
    open: '打开（现在生成）',
    openIn: '在实验中打开',
    details: '数据详情',
    stored: '已保存在这台手机上。',
    generating: '正在生成并保存… {pct} %',
    progressLabel: '正在生成 {title}',
    cancel: '取消',
    stopped: '已停止；这个示例没有保留任何数据。',
    leaveStops: '离开此界面会停止生成。',
    homeCard: '论文中的四个实验示例',
    homeCardText: 'Niu 等 2015 年的论文及其 iPhone 4：8 小时阿伦方差测试、每个位置 7 分钟的六位置标定、10°/20°/30° 的初始调平、2 分钟漂移测试。在“数据”中打开。',
    shortHeading: '你的数据和简短示例',
  },
);
