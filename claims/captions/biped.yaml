# The printed figure captions of claims/biped.yaml's paper, for the site's figure pages
# (gaitlab.site); the fields are described in claims/README.md.  Display only: never read
# by a computation.  The keys are the stems of the figures in figures/biped/.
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
  ours: "The red diamonds are the eigenvalues printed in the thesis (from claims/biped.yaml), drawn for comparison only; the other markers are ours (see the legend)."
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
  ours: "Our periods are drawn in absolute seconds (no offset axis) over at least 0.1 % of $T^*$, and their deviation $|T_k - T^*|$ on a log axis beside the integration tolerance $r_{tol} T^* + a_{tol}$: on the stable gait the deviation is about 1e-11 s, integration noise, not a transient."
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
  ours: "The red diamonds are the eigenvalues printed in the thesis (from claims/biped.yaml), drawn for comparison only; the other markers are ours (see the legend)."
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
  ours: "The red diamonds are the eigenvalues printed in the thesis (from claims/biped.yaml), drawn for comparison only; the other markers are ours (see the legend)."
  inputs: [parameters, slopes_deg]
walker:
  title: "Animation"
  caption: "Not a figure of the thesis: an animation of the stable gait, for orientation."
  inputs: [parameters, slopes_deg]
  file: walker.gif
