import { expect, test } from '@playwright/test';
import { tid } from './support.ts';

/** Lecturer mode's default course is the paper's (Table 7, Section 5); the guides ask its questions. In both languages. */
test('the lecturer screen shows the course as the paper ran it and prefills its durations and plan', async ({ page }) => {
  await page.goto('./#/lecturer');
  const card = tid(page, 'lecturer-paper-course');
  await expect(card).toContainText('The course as the paper ran it (Niu et al. 2015, Table 7)');
  await expect(tid(page, 'lecturer-paper-days').locator('tbody tr')).toHaveCount(4);
  await expect(tid(page, 'lecturer-paper-day-allan')).toContainText('recorded the night before');
  await expect(tid(page, 'lecturer-paper-steps').locator('li')).toHaveCount(4);
  await expect(tid(page, 'lecturer-paper-steps')).toContainText('predict the results before processing');
  // the form: 8 h Allan record (in minutes), 7 min per pose, 4 min per tilt, 2 min drift, the plan in the notes
  await expect(tid(page, 'course-durations-allanMinS')).toHaveValue('480');
  await expect(tid(page, 'course-durations-calibrationStaticS')).toHaveValue('420');
  await expect(tid(page, 'course-durations-levelingAverageS')).toHaveValue('240');
  await expect(tid(page, 'course-durations-driftS')).toHaveValue('120');
  await expect(tid(page, 'course-title')).toHaveValue(/four courses of one day/);
  await expect(tid(page, 'course-notes')).toHaveValue(/Day 1: Allan variance test\./);
  await tid(page, 'lecturer-make').click();
  await expect(tid(page, 'lecturer-link')).toBeVisible();

  await tid(page, 'language-switch').click();
  await expect(card).toContainText('论文中的课程安排（Niu 等 2015，表 7）');
  await expect(tid(page, 'lecturer-paper-day-allan')).toContainText('前一天晚上记录');
  await expect(tid(page, 'lecturer-paper-steps')).toContainText('学生在处理数据之前预测结果');
});

test('the calibration and drift guides ask the paper’s questions, marked as the paper’s, in both languages', async ({ page }) => {
  await page.goto('./#/guide/calibration');
  const marked = tid(page, 'guide-paper-question');
  await expect(marked).toHaveCount(2);
  await expect(marked.first()).toContainText('The paper’s question (Niu et al. 2015)');
  await expect(marked.nth(1)).toContainText('"two positions"');
  await page.goto('./#/guide/drift');
  await expect(marked).toHaveCount(2);
  await expect(marked.nth(1)).toContainText('velocity and position drift faster than attitude');
  await tid(page, 'language-switch').click();
  await expect(marked.nth(1)).toContainText('论文中的思考题（Niu 等 2015）');
  await expect(marked.nth(1)).toContainText('为什么速度和位置比姿态漂移得快');
});
