# Each paper's printed figure captions, for the site's figure pages (gaitlab.site).
# Like everything under claims/ this is the papers' text, read only for display
# beside our figures -- never by a computation.  Written from the papers by hand:
#   caption:  the caption as printed (OCR corrected, math in LaTeX);
#   text:     the paper's own sentence describing the figure, where it has one
#             (paraphrased to one or two sentences, no numbers copied that a claim
#             does not already hold);
#   inputs:   the dotted paths in config/<model>.yaml of the inputs we chose for
#             our figure (the site prints their values from the config).
# The keys under each model are the figure files' stems in figures/<model>/.
rod:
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
biped:
  fig2_1:
    title: "Figure 2.1"
    caption: "Phase portrait of a linear system on the form (2.17), initial conditions are depicted as circles on the closed orbits."
    inputs: []
  fig2_2:
    title: "Figure 2.2"
    caption: "Phase portrait of the Van der Pol equation with stable limit cycle, initial conditions are depicted as circles on the three trajectories."
    inputs: []
  fig4_1:
    title: "Figure 4.1"
    caption: "Illustration of a complete step of a periodic gait. The values $q_1$, $q_2$ are the angles in degrees of the stance leg (red) and swing leg (green) respectively."
    inputs: [parameters, slopes_deg]
  fig7_1:
    title: "Figure 7.1"
    caption: "Eigenvalues of the transition matrix $\\Xi(x_{\\star}^{-}, x_{\\star}^{+})$ for the stable periodic gait with $\\psi = 3.00$ degrees."
    inputs: [parameters, slopes_deg, search]
  fig7_2:
    title: "Figure 7.2"
    caption: "Time evolution of $q$, $\\dot{q}$ for unperturbed stable gait at $\\psi = 3.00$."
    inputs: [parameters, simulation]
  fig7_3:
    title: "Figure 7.3"
    caption: "Phase portrait of the unperturbed stable gait at $\\psi = 3.00$."
    inputs: [parameters, simulation]
  fig7_4:
    title: "Figure 7.4"
    caption: "Time between consecutive steps for the unperturbed stable gait at $\\psi = 3.00$."
    inputs: [parameters, simulation]
  fig7_5:
    title: "Figure 7.5"
    caption: "Phase portrait of the stable gait with perturbation $\\epsilon = [0.01, 0.01]^T$ in initial conditions at $\\psi = 3.00$."
    inputs: [parameters, perturbation, simulation]
  fig7_6:
    title: "Figure 7.6"
    caption: "Time evolution of $q$, $\\dot{q}$ for stable gait with perturbation $\\epsilon = [0.01, 0.01]^T$ in initial conditions at $\\psi = 3.00$."
    inputs: [parameters, perturbation, simulation]
  fig7_7:
    title: "Figure 7.7"
    caption: "Time between consecutive steps for stable gait with perturbation $\\epsilon = [0.01, 0.01]^T$ in initial conditions at $\\psi = 3.00$."
    inputs: [parameters, perturbation, simulation]
  fig7_8:
    title: "Figure 7.8"
    caption: "Eigenvalues of the transition matrix $\\Xi(x_{\\star}^-, x_{\\star}^+)$ for the unstable periodic gait with $\\psi = 3.00$ degrees."
    inputs: [parameters, slopes_deg, search]
  fig7_9:
    title: "Figure 7.9"
    caption: "Phase portrait of the unstable gait at $\\psi = 3.00$."
    inputs: [parameters, simulation]
  fig7_10:
    title: "Figure 7.10"
    caption: "Time between consecutive steps for the unstable gait at $\\psi = 3.00$."
    inputs: [parameters, simulation]
  fig7_11:
    title: "Figure 7.11"
    caption: "Time evolution of $q$, $\\dot{q}$ for unstable gait at $\\psi = 3.00$."
    inputs: [parameters, simulation]
  fig7_12:
    title: "Figure 7.12"
    caption: "Time between consecutive steps for asymmetric gait at $\\psi = 5.00$."
    inputs: [parameters, slopes_deg, perturbation, simulation]
  fig7_13:
    title: "Figure 7.13"
    caption: "Phase portrait of the asymmetric gait at $\\psi = 5.00$."
    inputs: [parameters, slopes_deg, perturbation, simulation]
  fig7_14:
    title: "Figure 7.14"
    caption: "Time evolution of $q$, $\\dot{q}$ for asymmetric gait at $\\psi = 5.00$."
    inputs: [parameters, slopes_deg, perturbation, simulation]
  fig7_15:
    title: "Figure 7.15"
    caption: "Eigenvalues of the transition matrix $\\Xi(x_{\\star}^{-}, x_{\\star}^{+})$ for asymmetric gait at $\\psi = 5.00$."
    inputs: [parameters, slopes_deg]
  walker:
    title: "Animation"
    caption: "Not a figure of the thesis: an animation of the stable gait, for orientation."
    inputs: [parameters, slopes_deg]
    file: walker.gif
hopper:
  fig4_hold:
    title: "Fig. 4"
    caption: "Simulation of hopping system: Hold position."
    text: "With the hold position in stance the motion is stable and converges to a fixed point, but the hopper hops in one place with an inclined upper body."
    inputs: [plant, published_inputs.gaits.hold, controller, simulation]
  fig5_mirror:
    title: "Fig. 5"
    caption: "Simulation of hopping system: Mirror image motion."
    text: "With the mirror-image motion in stance the hopper hops forwards in a symmetric gait and converges to the fixed point, slowly, since the input gain is computed at the fixed point and is not optimal."
    inputs: [plant, published_inputs.gaits.mirror, controller, simulation]
  fig6_double:
    title: "Fig. 6"
    caption: "Simulation of hopping system: Double angle motion."
    text: "With the double-angle motion in stance the hopper hops forwards in a non-symmetric gait."
    inputs: [plant, published_inputs.gaits.double, controller, simulation]
  fig7_upright:
    title: "Fig. 7"
    caption: "Simulation of hopping system: Upright motion."
    text: "With the upright motion in stance the hopper hops forwards in a non-symmetric gait; convergence is fast, as the controller cancels the initial condition."
    inputs: [plant, published_inputs.gaits.upright, controller, simulation]
  basin:
    title: "Range of convergence"
    caption: "Not a figure of the paper: the range of convergence of each gait that Sec. 6 discusses in words, computed with the full model."
    inputs: [basin]
