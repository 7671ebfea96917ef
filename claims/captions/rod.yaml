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
  inputs: [running_bar, fig9]
