# The printed figure captions of claims/hopper.yaml's paper, for the site's figure pages
# (gaitlab.site); the fields are described in claims/README.md.  Display only: never read
# by a computation.  The keys are the stems of the figures in figures/hopper/.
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
