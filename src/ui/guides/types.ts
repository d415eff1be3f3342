/**
 * Lab guides as data (issue 9): one guide per experiment plus an introduction, each in every
 * language of the app. Text is plain text with TeX math: inline `$…$` and display `$$…$$`
 * (KaTeX subset; `\$` is a literal dollar sign). No HTML is ever read from these strings.
 */
export type Lang = 'en' | 'zh-CN';
export const LANGS: readonly Lang[] = ['en', 'zh-CN'];

export type GuideId = 'intro' | 'allan' | 'calibration' | 'leveling' | 'drift';
export const GUIDE_IDS: readonly GuideId[] = ['intro', 'allan', 'calibration', 'leveling', 'drift'];

/** Pictures drawn by figures.ts (language-neutral: only symbols and numbers in them). */
export type FigureId =
  | 'device-frame'
  | 'static-table'
  | 'allan-slopes'
  | 'six-poses'
  | 'edge-turn'
  | 'inclined-board'
  | 'board-turned'
  | 'drift-growth';

export type Block =
  | { kind: 'p'; text: string }
  | { kind: 'list'; items: string[] }
  | { kind: 'figure'; figure: FigureId; caption: string }
  | { kind: 'note'; text: string };

export interface TheorySection {
  /** Stable id, the same in every language (the structure test compares them). */
  id: string;
  title: string;
  blocks: Block[];
}

export interface ProcedureStep {
  text: string;
  figure?: { figure: FigureId; caption: string };
}

export interface Pitfall {
  title: string;
  text: string;
}

export interface Question {
  q: string;
  hint?: string;
  /** One of the reference paper's own guiding questions (Niu et al. 2015, Section 5); marked so. */
  paper?: boolean;
}

/** One guide in one language. */
export interface GuideText {
  title: string;
  summary: string;
  objectives: string[];
  arrangement: {
    duration: string;
    equipment: string[];
    handIn: string[];
    before?: string;
  };
  theory: TheorySection[];
  procedure: ProcedureStep[];
  pitfalls: Pitfall[];
  questions: Question[];
  /** The experiment screen this guide belongs to, e.g. '#/allan'. */
  screenHref?: string;
}

export interface Guide {
  id: GuideId;
  text: Record<Lang, GuideText>;
}

/** Headings and labels of the guide page itself. */
export interface GuideUiText {
  guides: string;
  guideLink: string;
  homeCard: string;
  objectives: string;
  arrangement: string;
  duration: string;
  equipment: string;
  handIn: string;
  before: string;
  theory: string;
  procedure: string;
  pitfalls: string;
  questions: string;
  hint: string;
  /** The mark on the paper's own questions. */
  paperQuestion: string;
  openExperiment: string;
  allGuides: string;
  language: string;
  listIntro: string;
  loading: string;
  notFound: string;
}
