# The printed figure captions of claims/rod.yaml's paper, for the site's figure pages
# (gaitlab.site); the fields are described in claims/README.md.  Display only: never read
# by a computation.  The keys are the stems of the figures in figures/rod/.
fig2:
  title: "Fig. 2"
  caption: "Position and posture of bar."
  text: "Position x, y and posture $\\theta$ of the bar's centre in one hinged movement on level ground: experiment against simulation with the experimental bar."
  inputs: [experimental_bar, fig2]
fig4:
  title: "Fig. 4"
  caption: "Step length and maximum height."
  text: "Jump distance $S$ and maximum height $H_{max}$ of the centre of mass against the posture angle $\\theta^-$ just before the collision, translational and angular velocities before the collision fixed."
  ours: "Our same-edge $S$ is not drawn where end A never leaves the ground (shaded): the collision law (2)-(3) reverses the centre's speed along the bar, $\\dot L^+ = -e \\dot L^-$, and keeps the contact end stuck across it, so end A leaves along the bar with $\\dot L^+$. For $\\tan(\\theta^- + \\gamma) > -v_y/v_x$ the centre already moves away from the contact before the collision ($\\dot L^- > 0$), the rebound points end A into the ground, and it strikes again at once where it hit: $S = 0$ exactly, for every posture past $\\arctan(1/4) = 14.0$ deg at our chosen 4 m/s and -1 m/s (tests/test_figure_layout.py checks the limit against the simulated jump)."
  inputs: [experimental_bar, fig4]
fig6:
  title: "Fig. 6"
  caption: "Experimental result of passive running."
  text: "The paper's figure is the measured posture angle $\\theta$ against time on the treadmill; ours is the simulated counterpart from near the fixed point."
  inputs: [running_bar, slope, fig6]
fig7:
  title: "Fig. 7"
  caption: "Slope angle and average velocity."
  text: "Average velocity $\\bar{v}_f$ of the fixed point against the slope angle $\\gamma$; the small circle is the experiment, the dashed line the treadmill's limit."
  inputs: [running_bar, fig7]
fig8:
  title: "Fig. 8"
  caption: "Slope angle and $\\max |\\lambda|$."
  text: "Largest absolute eigenvalue of the return map's Jacobian against the slope angle $\\gamma$, the Jacobian obtained from the simulation."
  inputs: [running_bar, fig8]
fig9:
  title: "Fig. 9"
  caption: "Stability region."
  text: "The stability region (shaded) in the plane of $(\\partial \\theta_{k+1}^+/\\partial \\theta_k^+)|_f$ and $(\\partial \\theta_{k+1}^+/\\partial \\dot{\\theta}_k^+)|_f$, with the fixed point as a small circle."
  ours: "The axes are framed to hold both the whole stability triangle and the fixed point; the dashed, dotted and dash-dotted lines are the boundaries (32), (31) and (30) drawn across the view, so the fixed point is seen outside (31) and (32)."
  inputs: [running_bar, fig9]
