import type { GuideText } from '../types.ts';

const t = String.raw;

/** 实验二：六位置标定（简体中文）。 */
export const CALIBRATION_ZH: GuideText = {
  title: '实验二 · 六位置标定',
  summary: '使手机各轴依次朝上、朝下，并绕各轴旋转整圈，估计加速度计和陀螺的零偏、标度因数和非正交误差。',
  screenHref: '#/calibrate',
  objectives: [
    '理解 IMU 的确定性误差模型：零偏、标度因数和非正交误差。',
    '利用手机和直角边完成六位置静态试验和转动试验。',
    '用最小二乘法估计加速度计参数，用静态位置和 360° 转动估计陀螺参数。',
    '进行误差补偿，并判断补偿能改善什么、不能改善什么。',
  ],
  arrangement: {
    duration: '约 45 分钟：测量 15 分钟，其余时间用于数据处理和检验。',
    equipment: ['手机（若手机壳不平整请取下）', '一张水平的桌子（用初始对准页面检查）', '一个带直角边的盒子或厚书，用于靠紧手机'],
    handIn: [
      '你手机的标定参数文件（JSON）。',
      '零偏、标度因数和非正交误差的表格，包括 1σ 和单位。',
      '补偿后的检验：手机屏幕朝上和朝下时，原始值与标定后数值的对比。',
      '简短讨论：对你的手机而言哪些误差项是重要的。',
    ],
    before: '阅读导论指导书，牢记设备坐标系。',
  },
  theory: [
    {
      id: 'model',
      title: '误差模型（Niu 等，2015，式 4–9）',
      blocks: [
        { kind: 'p', text: t`传感器的输出（记为 $\hat{\ }$）是真实比力 $\mathbf{f}$ 和角速度 $\boldsymbol{\omega}$ 经过一个矩阵变换、加上零偏并叠加噪声的结果：` },
        { kind: 'p', text: t`$$\hat{\mathbf{f}} = (\mathbf{I} + \mathbf{S}_a + \mathbf{N}_a)\,\mathbf{f} + \mathbf{b}_a + \mathbf{w}_a$$` },
        { kind: 'p', text: t`$$\hat{\boldsymbol{\omega}} = (\mathbf{I} + \mathbf{S}_g + \mathbf{N}_g)\,\boldsymbol{\omega} + \mathbf{b}_g + \mathbf{w}_g$$` },
        { kind: 'p', text: t`$\mathbf{S}$ 的对角线为标度因数误差，$\mathbf{N}$ 的非对角元素为非正交误差（交叉耦合）：` },
        { kind: 'p', text: t`$$\mathbf{S} = \begin{bmatrix} s_x & 0 & 0 \\ 0 & s_y & 0 \\ 0 & 0 & s_z \end{bmatrix}, \qquad \mathbf{N} = \begin{bmatrix} 0 & n_{xy} & n_{xz} \\ n_{yx} & 0 & n_{yz} \\ n_{zx} & n_{zy} & 0 \end{bmatrix}$$` },
        { kind: 'p', text: t`行对应传感器输出轴，列对应真实输入轴：$n_{yx}$ 表示真实 $x$ 向输入有多少出现在 $y$ 轴输出中。已知 $\mathbf{M} = \mathbf{I} + \mathbf{S} + \mathbf{N}$ 和 $\mathbf{b}$ 后，补偿公式为` },
        { kind: 'p', text: t`$$\begin{gathered} \mathbf{f} = (\mathbf{I} + \mathbf{S}_a + \mathbf{N}_a)^{-1}\,(\hat{\mathbf{f}} - \mathbf{b}_a), \\ \boldsymbol{\omega} = (\mathbf{I} + \mathbf{S}_g + \mathbf{N}_g)^{-1}\,(\hat{\boldsymbol{\omega}} - \mathbf{b}_g) . \end{gathered}$$` },
        { kind: 'p', text: t`噪声 $\mathbf{w}$ 无法补偿，它正是阿伦方差实验所测量的对象。` },
      ],
    },
    {
      id: 'six-position',
      title: '六位置法与最小二乘',
      blocks: [
        { kind: 'figure', figure: 'six-poses', caption: t`六个位置：$+x$、$-x$、$+y$、$-y$、$+z$、$-z$ 分别朝上。每个位置上真实比力在一个轴上为 $\pm g$，其余两轴为零。` },
        { kind: 'p', text: t`简单的加减就能得到大部分参数。$x$ 轴朝上和朝下时，$\hat f_x^{\uparrow} = (1+s_x)\,g + b_x$，$\hat f_x^{\downarrow} = -(1+s_x)\,g + b_x$，因此` },
        { kind: 'p', text: t`$$\begin{gathered} b_x = \frac{\hat f_x^{\uparrow} + \hat f_x^{\downarrow}}{2}, \\ s_x = \frac{\hat f_x^{\uparrow} - \hat f_x^{\downarrow}}{2g} - 1, \\ n_{yx} = \frac{\hat f_y^{\uparrow} - \hat f_y^{\downarrow}}{2g} . \end{gathered}$$` },
        { kind: 'p', text: t`一次求出全部十二个参数：将六个位置的平均输出按列组成 $\mathbf{U}$（$3\times 6$），将真实输入加上一行 1 按列组成 $\mathbf{A}$（$4\times 6$）：` },
        { kind: 'p', text: t`$$\begin{gathered} \mathbf{U} = [\,\mathbf{M}\ \ \mathbf{b}\,]\,\mathbf{A}, \\ \mathbf{A} = \begin{bmatrix} g & -g & 0 & 0 & 0 & 0 \\ 0 & 0 & g & -g & 0 & 0 \\ 0 & 0 & 0 & 0 & g & -g \\ 1 & 1 & 1 & 1 & 1 & 1 \end{bmatrix} \end{gathered}$$` },
        { kind: 'p', text: t`其最小二乘解（Niu 等，2015，附录 A）为` },
        { kind: 'p', text: t`$$[\,\mathbf{M}\ \ \mathbf{b}\,] = \mathbf{U}\,\mathbf{A}^{\mathsf{T}}\left(\mathbf{A}\mathbf{A}^{\mathsf{T}}\right)^{-1} .$$` },
        { kind: 'p', text: t`十八个测量值确定十二个未知数；残差反映了模型和你所摆的位置符合得如何。` },
      ],
    },
    {
      id: 'gyro',
      title: '陀螺：静态位置与 360° 转动',
      blocks: [
        { kind: 'p', text: t`静止时陀螺敏感到地球自转角速度；其垂直分量 $\omega_U = \omega_{ie}\sin L$ 在轴 $i$ 朝上和朝下时符号相反，因此上下两个位置相加即可将其抵消：$b_i = (\bar\omega_i^{\uparrow} + \bar\omega_i^{\downarrow})/2$。` },
        { kind: 'p', text: t`地球自转角速度（$15\ ^\circ/\mathrm{h}$）太小，无法用来确定标度因数：1 % 的误差只使其改变 $0.15\ ^\circ/\mathrm{h}$，完全淹没在噪声中。因此改为让手机绕朝上的轴 $j$ 精确转动一整圈，先逆时针、再顺时针。对每次转动积分扣除零偏后的输出：` },
        { kind: 'p', text: t`$$\begin{gathered} \int (\hat{\boldsymbol{\omega}} - \mathbf{b}_g)\,\mathrm{d}t = \mathbf{M}_g\,(\pm 2\pi\,\mathbf{e}_j), \\ \mathbf{M}_g[:, j] = \frac{\int_{\circlearrowleft} - \int_{\circlearrowright}}{4\pi}  \end{gathered}$$` },
        { kind: 'p', text: t`（$\circlearrowleft$ 为逆时针，$\circlearrowright$ 为顺时针；$\mathbf{e}_j$ 为轴 $j$ 的单位向量），由此得到标度因数 $s_j = M_{jj} - 1$ 以及该列的非正交误差 $n_{ij}$。1 % 的标度因数误差会使 360° 的转动读数为 363.6°。` },
      ],
    },
    {
      id: 'edge',
      title: '为什么直角边很重要',
      blocks: [
        { kind: 'p', text: t`若某个位置偏离了一个小角度 $\delta$，朝上的轴只损失 $g(1-\cos\delta) \approx g\delta^2/2$（$1^\circ$ 时为 150 ppm），但本应为零的轴却得到 $g\sin\delta \approx g\delta$——$1^\circ$ 时为 $0.17\ \mathrm{m/s^2}$，除非它在朝上和朝下之间相互抵消，否则会被当作 17 500 ppm 的非正交误差。桌面水平和直角准确比延长平均时间更重要。` },
      ],
    },
  ],
  procedure: [
    { text: '用初始对准页面检查桌面（横滚角和俯仰角在零点几度以内）。把用于靠紧手机的盒子放在桌上。' },
    { text: '打开“标定”。选择传感器（或选择虚拟手机进行练习）以及每个位置的静止时间（20 秒是一个不错的起点）。' },
    { text: t`静态位置：依次使各轴朝上、再朝下，并将手机靠紧直角边——右侧边朝上（$+x$）、左侧边朝上（$-x$）、顶边朝上（$+y$）、底边朝上（$-y$）、屏幕朝上（$+z$）、屏幕朝下（$-z$）。松手并保持静止；手机静止后应用自动开始记录，并自动进入下一步。`, figure: { figure: 'six-poses', caption: '±x 和 ±y 时将手机侧立并靠紧盒子；±z 时平放。记录期间不要用手扶。' } },
    { text: '转动：在每个轴朝上时，将手机贴着桌面转动一整圈——从上方看逆时针 360°，回到起始标记处重新靠紧直角边；然后顺时针重复一次。', figure: { figure: 'edge-turn', caption: '每次转动都从同一条边的同一个标记处开始并结束，使转角恰好为 360°。' } },
    { text: '在结果显示之前，预测 z 轴加速度计零偏的符号和大小。' },
    { text: '查看表格：各参数、其 1σ 以及残差；超出典型范围的数值会被标出。保存标定参数。' },
    { text: '检验：将手机屏幕朝上和朝下放置，比较原始比力和标定后的比力；标定后两者都应等于 g。' },
  ],
  pitfalls: [
    { title: '用手扶着手机。', text: '手不可能完全静止：均值会变化、噪声会增大，向导会拒绝该位置。把手机靠紧直角边，松手，然后等待。' },
    { title: '桌子晃动或倾斜。', text: '倾斜表现为非正交误差（见原理部分），晃动表现为噪声。选一张厚重的桌子并用初始对准页面检查，值得花这个功夫。' },
    { title: '手机壳和摄像头凸起。', text: '手机压在摄像头凸起上会倾斜一度左右。请取下手机壳，或把手机放在一本平整的书上，使其放置平稳。' },
    { title: 'Chrome 的取整。', text: t`取整步长为 $0.1\ \mathrm{m/s^2}$ 且传感器非常安静时，取整后采样的平均值可能偏差多达半个步长，即 $0.05\ \mathrm{m/s^2}$：这就是 Chrome 下零偏的分辨率。` },
    { title: '转动不足 360°。', text: '少转几度会直接表现为标度因数误差。请利用起始标记；转动要平稳，在几秒内完成，不要把手机抬起。' },
    { title: '屏幕锁定或页面被关闭。', text: '此时浏览器不提供任何样本。向导运行期间应用会保持屏幕常亮；如果页面仍被关闭，请重新打开标定页面并继续：已通过的步骤会保留，中断处标记为数据间断，当时正在进行的那一步从头开始。' },
    { title: '温度。', text: '零偏随温度变化。请在实际使用手机的温度下标定，不要在刚充完电或日晒之后进行。' },
    { title: 'iOS 的陀螺零偏修正。', text: 'Core Motion 可能已经扣除了陀螺零偏，因此 iPhone 上的陀螺零偏可能接近零，并在记录过程中变化。请在报告中如实说明。' },
  ],
  questions: [
    { paper: true, q: '确定性误差（零偏、标度因数、非正交误差）如何影响导航解算结果？以表 4 中的加速度计零偏 b_z = 8066 mGal 为例：仅它一项在 60 s 内会使位置偏离多远？', hint: t`未补偿的加速度计零偏被积分两次：$\tfrac12 b t^2 = \tfrac12 \cdot 0.0807\,\mathrm{m/s^2} \cdot (60\,\mathrm s)^2 \approx 145$ m，即论文中的“约 150 m”。标度因数和非正交误差相当于随姿态和转动而变化的零偏（17 000 ppm 的 $m_{xz}$ 会把 z 轴上的 1 g 变成 x 轴上的 0.17 m/s²）。` },
    { paper: true, q: '为什么每个轴要用朝上和朝下“两个位置”？', hint: t`朝上时该轴读数为 $b + (1+s)g$，朝下时为 $b - (1+s)g$：两者之和的一半是零偏，之差的一半除以 $g$ 是 $1+s$。一个位置无法把零偏和标度因数分开；两个位置互相抵消对方，重力值的误差和其他轴的误差也在一阶上抵消。` },
    { q: '加速度计模型有多少个参数？六个位置能提供多少个数值？残差说明了什么？', hint: '十二个未知数（3 个零偏、3 个标度因数、6 个非正交误差）对应 18 个测量值；残差大说明某个位置与模型假设不符。' },
    { q: t`为什么直角边 $1^\circ$ 的误差主要影响非正交误差，而几乎不影响标度因数？`, hint: t`对其他轴是一阶影响（$g\sin\delta$），对朝上的轴是二阶影响（$g(1-\cos\delta)$）。` },
    { q: '为什么不能用地球自转角速度标定手机陀螺的标度因数，而靠着直角边手动转动 360° 却可以？' },
    { q: '你对 z 轴加速度计零偏的预测是否正确？你预期的符号和大小是什么？为什么？' },
    { q: '明天再标定一次。零偏是否相同？把差值与阿伦方差实验得到的零偏不稳定性进行比较。', hint: '逐次启动重复性和温度相关性不会体现在阿伦曲线中，因为它只反映一次运行内的情况。' },
    { q: t`$\mathbf{N}$ 有六个独立元素。它的对称部分描述什么？反对称部分又描述什么？`, hint: '对称部分是传感器各轴之间真正的非正交；反对称部分是整个传感器三轴组件相对手机外壳的一个微小转动（安装误差）。' },
    { q: '补偿之后，还有哪些因素限制精度？' },
  ],
};
