import { PAPER_TEXTS } from '../../../core/paper/texts.ts';
import { defineMessages } from '../i18n.ts';

/** What the app says about the reference paper (Niu 等 2015), in Chinese (src/core/paper/texts.ts). */
export const tCorePaper = defineMessages(PAPER_TEXTS.en, {
  citation: 'Niu 等 2015，Educ. Sci. 5, 26–46',
  paperExample: '论文中的示例（iPhone 4，2015 年）',
  unitsReading:
    '表 3 印刷的白噪声单位丢失了根号（"deg/ h"、"m/s/ h"）。若读作 °/√h，陀螺仪数值约为 L3G4200D 数据手册' +
    '（0.03 °/s/√Hz）的 50 倍；若读作 °/h/√Hz，94.2–123.1 °/h/√Hz = 0.026–0.034 °/s/√Hz，与数据手册一致，' +
    '也符合论文所说“与表 1 相符”，因此 Inertial Lab 采用 °/h/√Hz 和 (m/s)/h/√Hz。',
  profileName: 'iPhone 4（论文的表 4 和表 5）',
  profileDevice: 'Niu 等 2015 年测试的 iPhone 4（不是你的手机）',
  profileProvenance:
    '论文的表 4 和表 5（Niu 等 2015），统一换算一次：mGal × 1e-5 → m/s²，°/h ÷ 3600 → °/s，' +
    'ppm × 1e-6 → M = I + S + N（行 = 输出轴）。这不是你手机的标定结果；论文未给出重力值，' +
    '因此使用实验室所在位置的重力（WGS-84）。',
  reasonInstability: '误差的不稳定性（温度）',
  reasonNoise: '传感器噪声',
  reasonAttitude: '姿态误差把重力投影到水平通道',
  courseObjectives_allan: '阿伦方差方法的原理；识别随机误差项及其参数',
  courseFirst_allan: '熟悉阿伦方差软件包，绘制阿伦方差图',
  courseSecond_allan: '找出主要误差成分并确定其参数',
  courseObjectives_calibration: '传感器误差与补偿模型；确定性误差的六位置标定',
  courseFirst_calibration: '数据采集',
  courseSecond_calibration: '计算传感器误差',
  courseObjectives_leveling: '调平算法；姿态角',
  courseFirst_leveling: '数据采集',
  courseSecond_leveling: '计算横滚角和俯仰角',
  courseObjectives_drift: 'IMU 误差补偿的效果；惯导解算；漂移特性',
  courseFirst_drift: '采集 IMU 数据并补偿误差',
  courseSecond_drift: '分别用原始数据和补偿后的数据计算姿态、速度和位置',
  step1: '内容、目标、理论和术语',
  step2: '实际应用场景',
  step3: '实验步骤，然后学生在教师指导下设计并完成实验',
  step4: '学生在处理数据之前预测结果，然后进行比较',
});
