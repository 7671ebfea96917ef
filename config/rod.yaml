# Bouncing rod: Miyamoto, Sano, Ikemata, Maruyama, Fujimoto,
# "A Study of Bouncing Rod Dynamics Aiming at Passive Running".
# Every physical value with its unit and source; every input the paper leaves
# unspecified is listed under `choices` and reported.  The running bar of the
# treadmill experiment (Sec. III-A, e = 0.001 of Sec. IV-C) and g are the model's
# defaults, declared once in src/gaitlab/rod/parameters.yaml; a run overrides them
# here (`running_bar: {e: {value: 0.01, unit: "1"}}`, `g: {value: 9.8, unit: m/s^2}`).
rod:
  experimental_bar:            # the glass-fibre pole-vault bar of the basic experiment
    M: {value: 0.78, unit: kg, source: "Sec. II-A"}
    I: {value: 0.2424, unit: kg m^2, source: "Sec. II-A (about the centre of gravity)"}
    L: {value: 1.93, unit: m, source: "Sec. II-A"}
    e: {value: 0.44, unit: "1", source: "Sec. II-C (simple collision experiment)"}
  slope: {value: 18.5, unit: deg, source: "Sec. III-B (best slope angle of the experiment)"}
  fig2:                        # one hinged movement of the experimental bar on level ground
    theta_minus_deg: -30.0     # posture before the collision (backward inclining, Sec. II-A)
    vertical_speed: -1.0       # m/s before the collision
    spin: 0.0                  # rad/s before the collision
    collision_time: 0.063      # s, Sec. II-A: the collision happens at 0.063 s
    duration: 0.6              # s
  fig4:                        # S and H_max against theta-, experimental bar, level ground
    horizontal_speed: {value: 4.0, unit: m/s, source: "Sec. II-A (horizontal speed at the collision)"}
    vertical_speed: -1.0       # m/s before the collision: not given in the paper
    spin: 0.0                  # rad/s before the collision: not given in the paper
    theta_minus_deg: {start: -80.0, stop: 80.0, num: 321}
    sensitivity_vertical_speed: [-0.25, -0.5, -1.0, -1.5, -2.0, -3.0]
    sensitivity_spin: [-4.0, -2.0, 0.0, 2.0, 4.0, 6.0]
  fig6:                        # passive running started near the fixed point (simulated Fig. 6)
    perturbation_theta: 1.0e-4 # rad added to theta_f+
    max_steps: 60
    upright_limit_deg: 45.0    # a step "survives" while the posture at collision stays within this of vertical
  fig7: {gamma_deg: {start: 5.0, stop: 45.0, num: 81}}
  fig8: {gamma_deg: {start: 5.0, stop: 45.0, num: 41}}
  fig9: {slope_deg: 18.5}
  choices:
    - id: g
      text: "g = 9.81 m/s^2; the paper does not state g."
    - id: bar_symmetric
      text: "The centre of mass is at the middle of the bar (l = L/2) for both bars, including the weighted treadmill bar."
    - id: hinge
      text: "At the collision the contact end sticks across the bar's axis (the hinge of the 'hinged movement'); with the axial restitution (2) and the angular momentum balance (3) this closes the impact law; it is the law the appendix (34)-(35) assumes."
    - id: clearance
      text: "Every reset leaves the contact end 1e-10 m above the slope, so that its event indicator is strictly positive after the impact (FMI importers then see the next crossing); it shifts the fixed point by ~1e-9."
    - id: fig4_inputs
      text: "Fig. 4: level ground, the experimental bar, horizontal speed 4 m/s (given); vertical speed -1 m/s and no spin before the collision (not given). S is the horizontal distance from the collision point to where the named end next reaches the ground; H_max the greatest height of the centre of mass after the collision. The sensitivity of the H_max peak to the two unknown inputs is tabulated."
    - id: fig2_inputs
      text: "Fig. 2: the experimental bar at 4 m/s horizontally, posture -30 deg, vertical speed -1 m/s and no spin before the collision at 0.063 s; the paper gives only the speed and the collision time."
    - id: fig7_treadmill
      text: "Fig. 7: the treadmill's limit speed is not published; the figure marks the 16 deg bound and the speed our model gives there (the limit the paper's statement implies)."
    - id: fig9_slope
      text: "Fig. 9 is drawn at the experimental slope, 18.5 deg, with the running bar and e = 0.001."
    - id: fig6_start
      text: "Simulated Fig. 6: the running bar started at the closed-form fixed point with theta+ perturbed by 1e-4 rad; a step counts while the posture at collision stays within 45 deg of vertical."
