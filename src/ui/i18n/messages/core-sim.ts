import { SIM_TEXTS } from '../../../core/sim/texts.ts';
import { defineMessages } from '../i18n.ts';

/** What the virtual phone (presets, examples, scenarios) says to the user, in Chinese (src/core/sim/texts.ts). */
export const tCoreSim = defineMessages(SIM_TEXTS.en, {
  unitsNote:
    '加速度计：零偏和零偏不稳定性以 mGal 为单位（1 mGal = 1e-5 m/s² ≈ 1.02 µg），速度随机游走以 m/s/√h 为单位' +
    '（÷ 60 → m/s²·√s；数据手册中以 µg/√Hz 给出的噪声密度按同一个 N 读取），速率随机游走以 mGal/√h 为单位，' +
    '斜坡以 mGal/h 为单位。陀螺仪：零偏和零偏不稳定性以 °/h 为单位（÷ 3600 → °/s），角度随机游走以 °/√h 为单位' +
    '（÷ 60 → °/s·√s），速率随机游走以 °/h/√h 为单位，斜坡以 °/h² 为单位。标度因数和非正交误差以 ppm 为单位' +
    '（M = I + S + N，行 = 输出轴，列 = 输入轴）。零偏不稳定性 B 是闪烁噪声系数：' +
    '阿伦方差曲线的平底为 0.664·B。量化步长以记录的单位给出（m/s²、°/s）。',
  iphone4Title: 'iPhone 4（Niu 等 2015，表 1、3、4、5）',
  iphone4Provenance:
    'Niu 等 2015，表 1、3、4、5（Educ. Sci. 5, 26–46）：零偏、标度因数和非正交误差与表 4、表 5 完全一致；' +
    '白噪声取表 3，按数据手册的读法读作 °/h/√Hz 和 (m/s)/h/√Hz' +
    '（94.2/106.3/123.1 °/h/√Hz = 角度随机游走 1.57/1.77/2.05 °/√h；5.7/6.1/7.7 (m/s)/h/√Hz = 速度随机游走 0.095/0.102/0.128 (m/s)/√h；' +
    '若读作 °/√h，陀螺仪噪声将是 L3G4200D 数据手册的 50 倍）；加速度计零偏不稳定性取表 3' +
    '（25/30/35 mGal）；表 1 的分辨率作为取整（每个数字量 1 mg 和 0.07 °/s）；100 Hz，与论文的记录软件相同。' +
    '以下是我们的选择，并非论文给出：陀螺仪零偏不稳定性 0.5 °/h（足够小，使 8 小时的记录看不到谷底，与论文的发现一致），' +
    '以及加速度计的速率随机游走，使曲线在平底之后于 8 小时内回升，从而出现论文读取的谷底（34/41/47 mGal/√h）。',
  currentTitle: '典型的现代手机',
  currentProvenance:
    '有依据的合理数值，并非实测：噪声密度与当前消费级六轴 IMU 数据手册给出的量级相当' +
    '（≈ 80 µg/√Hz，≈ 0.004 °/s/√Hz）；零偏、标度因数和安装误差为手机出厂标定后常见的量级' +
    '（数十 mg，约 0.1–0.5 °/s，0.1–1 %）。',
  chromeTitle: '典型的现代手机，Chrome 浏览器（0.1 m/s²、0.1 °/s 取整）',
  chromeProvenance: '{base}取整步长与 Chrome 的处理一致（docs/platform.md）。',
  idealTitle: '理想传感器（无误差）',
  idealProvenance: '按构造精确：b = 0，M = I，无噪声，无量化。',
  exAllanTitle: '阿伦方差：静止 2 小时（虚拟 iPhone 4）',
  exAllanDescription: '手机屏幕朝上平放在桌上两小时，60 Hz，带有浏览器的迟到帧。请在阿伦方差界面中打开。',
  exCalibrationTitle: '六位置标定，含 360° 转动',
  exCalibrationDescription: 'x/y/z 轴分别朝上、朝下各 30 s，然后绕每个轴正反各转一整圈。',
  exLevelingTitle: '初始调平：六个倾斜姿态',
  exLevelingDescription: '六个已知横滚角和俯仰角的静止姿态（pos1 … pos6），每个 30 s。',
  exDriftTitle: '漂移测试：静止 120 s',
  exDriftDescription: '近似水平，静止两分钟：对其积分，观察位置和姿态的漂移。',
  exPaperAllanTitle: '论文中的阿伦方差测试：静止 8 小时（iPhone 4，100 Hz）',
  exPaperAllanDescription:
    '与 Niu 等 2015 年的论文相同：屏幕朝上放在稳定的平台上 8 小时，100 Hz，位于武汉实验室的纬度（北纬 30.53°），' +
    '使用论文中的 iPhone 4。时间戳来自传感器自身的时钟，与论文所用记录软件写出的一致（没有浏览器的迟到帧）。' +
    '共 288 万个样本，在你第一次打开时于这台手机上生成。',
  exPaperCalibrationTitle: '论文中的六位置标定：每个位置 7 分钟，含 2π 转动',
  exPaperCalibrationDescription:
    '与 Niu 等 2015 年的论文相同：x、y、z 轴分别朝上、朝下各 7 分钟，然后绕 x、y、z 轴逆时针和顺时针各转一整圈（2π）；' +
    '100 Hz，传感器自身的时钟（没有浏览器的迟到帧），论文中的 iPhone 4，位于武汉实验室。',
  exPaperLevelingTitle: '论文中的初始调平：横滚角 10°、20°、30°，各 4 分钟',
  exPaperLevelingDescription:
    '表 6 中转台的三个倾斜位置：俯仰角 −0.3826° 时横滚角为 10.0254°、20.0254° 和 30.0254°，各 4 分钟' +
    '（pos1 … pos3）；100 Hz，传感器自身的时钟（没有浏览器的迟到帧），论文中的 iPhone 4。',
  exPaperDriftTitle: '论文中的漂移测试：在水平平台上静止 2 分钟',
  exPaperDriftDescription:
    '与 Niu 等 2015 年的论文相同：z 轴朝上放在水平平台上（y 轴指北），静止 2 分钟，100 Hz，传感器自身的时钟' +
    '（没有浏览器的迟到帧）：分别用原始数据和补偿后的数据进行惯导解算，比较漂移。',
});
