format: 2
body:
  core:
    left:
      type: hinge
      rotation: 1
      attachment:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          rotation: 1
    back:
      type: hinge
      rotation: 1
      attachment:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          rotation: 1
    right:
      type: hinge
      rotation: 1
      attachment:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          rotation: 1
  servo:
    range: 1.0471975511965979
    effort: 0.948013269
    velocity: 6.338968228
    armature: 0.002
    kp: 5.0
    kd: 0.05
controller:
  brains:
    follow:
      weights:
        oscillators:
        - w_yx: 1.587174213606957
          w_xy: 0.5132178042871948
          w_out: 1.9629485342514634
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.777508043960291
          w_xy: 2.8264044617658004
          w_out: 0.04569677986002922
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.647716105788153
          w_xy: -1.4692145270887975
          w_out: -1.9784049108528088
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.562734580679809
          w_xy: -2.871738016964083
          w_out: -1.223346096677956
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.749378683565326
          w_xy: -2.4946205852472825
          w_out: -1.6310383983726768
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.12891746431614823
          w_xy: -1.9013223494492884
          w_out: -1.897386884285266
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.345051997719159
          w_xy: 0.5014934907620783
          w_out: -1.722921453808624
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.4474806461851801
          w_xy: 2.830370067346578
          w_out: 1.2923971997485564
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.8346446136348784
          w_xy: -1.4588315311247126
          w_out: 1.285783915911555
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -1.435069754568406
        - from: 1
          to: 0
          weight: 2.7061995810228012
        - from: 0
          to: 2
          weight: 1.2780205888829426
        - from: 2
          to: 0
          weight: -0.986405711004033
        - from: 0
          to: 3
          weight: -2.6207384652693437
        - from: 3
          to: 0
          weight: -2.606643473788998
        - from: 0
          to: 6
          weight: 1.8744714778168634
        - from: 6
          to: 0
          weight: -2.1097224545465725
        - from: 1
          to: 2
          weight: 2.8392462665362235
        - from: 2
          to: 1
          weight: 0.81847097883918
        - from: 3
          to: 4
          weight: 0.3042971407619619
        - from: 4
          to: 3
          weight: 1.9298470028144925
        - from: 3
          to: 5
          weight: -1.01375489800503
        - from: 5
          to: 3
          weight: 2.253122215145748
        - from: 3
          to: 6
          weight: -2.414726713739986
        - from: 6
          to: 3
          weight: 2.8782826580886867
        - from: 4
          to: 5
          weight: -0.5778997880729934
        - from: 5
          to: 4
          weight: 1.1774378041115057
        - from: 6
          to: 7
          weight: 2.450792619935452
        - from: 7
          to: 6
          weight: 1.59916482774775
        - from: 6
          to: 8
          weight: -2.5480887393535934
        - from: 8
          to: 6
          weight: 2.700061977662389
        - from: 7
          to: 8
          weight: 1.2908089947454937
        - from: 8
          to: 7
          weight: -2.77212914901241
      steering: 1.0
    rotate:
      weights:
        oscillators:
        - w_yx: 1.9825447858736804
          w_xy: -2.566244489748057
          w_out: 1.2832983375945741
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.750650792724875
          w_xy: 2.983100800710721
          w_out: -0.5110550970680023
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.998852588874564
          w_xy: -2.8361172119163784
          w_out: -0.3577833556057648
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.7386997470515615
          w_xy: -2.9798175995232885
          w_out: 0.530111866063129
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.7063135287120668
          w_xy: 2.1938859063679725
          w_out: 1.1266024490450013
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.7653958933620703
          w_xy: 0.13920583798527897
          w_out: -1.9888204333800223
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.46182987099638595
          w_xy: -0.44785428598417354
          w_out: 1.9999944468714645
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.6760839752212233
          w_xy: -0.8532798215158313
          w_out: -1.8089836188152117
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.573539190066288
          w_xy: 1.993134360818365
          w_out: 1.2760543607642947
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 1.1897111868962156
        - from: 1
          to: 0
          weight: -2.986064369824894
        - from: 0
          to: 2
          weight: 0.28041207062550944
        - from: 2
          to: 0
          weight: 2.377315954089967
        - from: 0
          to: 3
          weight: -2.9206009902376153
        - from: 3
          to: 0
          weight: -0.21253265708569635
        - from: 0
          to: 6
          weight: 2.9273601785508863
        - from: 6
          to: 0
          weight: -2.1160122087301785
        - from: 1
          to: 2
          weight: -2.245965167924326
        - from: 2
          to: 1
          weight: 2.8264294300772588
        - from: 3
          to: 4
          weight: -2.8234337732488726
        - from: 4
          to: 3
          weight: 2.8485690856987524
        - from: 3
          to: 5
          weight: 1.3338385163260071
        - from: 5
          to: 3
          weight: 2.929186805256833
        - from: 3
          to: 6
          weight: -1.9309194826361793
        - from: 6
          to: 3
          weight: -0.8766113428635667
        - from: 4
          to: 5
          weight: 1.0550342156437647
        - from: 5
          to: 4
          weight: -2.5614024705786935
        - from: 6
          to: 7
          weight: 0.4768073568292803
        - from: 7
          to: 6
          weight: 2.3629428932049867
        - from: 6
          to: 8
          weight: 1.3687680331742302
        - from: 8
          to: 6
          weight: -2.988230367143979
        - from: 7
          to: 8
          weight: 0.8251465906725486
        - from: 8
          to: 7
          weight: -2.9240060154696264
  tree:
    initial: rotate
    transitions:
    - from: rotate
      to: follow
      when:
        angle_below: 0.2
    - from: follow
      to: stop
      when:
        distance_below: 0.3
      reached: true
    - from: follow
      to: rotate
      when:
        any:
        - angle_above: 0.8
        - lost_for: 1.0
    - from: stop
      to: rotate
      when:
        not: all_reached
physics:
  control_period: 0.016666666666666666
  steps_per_control: 1
  solver_iterations: 4
  friction: 1.0
  self_collision: true
  max_speed: 5.0
  max_penetration: 0.01
  refinements: 2
  refine: restart
  prediction_distance: 0.02
  stabilization_iterations: 1
  ccd: true
provenance:
  body_individual: 371
  body_phase1_objectives:
    follow: 0.18956537230509019
    rotation: 3.3169244704345395
  evolve_generations: 30
  learn_generations: 40
  run: runs/quick-sweep/seed-05
  seed: 5
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 48.01176183341792
      generation: 11
      individual: 661
    follow:
      fitness: 1.0794883220804763
      generation: 23
      individual: 1478
  params:
    seed: 5
    evaluation:
      duration: 50.0
      sample_period: 0.2
      rotation: net
      target:
      - 5.0
      - 0.0
      steering: 1.0
      follow:
        p1: 0.01
        epsilon: 1e-6
        penalise_retreat: true
      physics:
        control_period: 0.016666666666666666
        steps_per_control: 1
        solver_iterations: 4
        friction: 1.0
        self_collision: true
        max_speed: 5.0
        max_penetration: 0.01
        refinements: 2
        refine: restart
        prediction_distance: 0.02
        stabilization_iterations: 1
        ccd: true
    evolve:
      population: 30
      offspring: 15
      generations: 30
      tournament: 2
    learn:
      population: 30
      offspring: 15
      generations: 40
      tournament: 2
    neat:
      add_connection: 0.08
      add_node: 0.01
      weights: 0.9
      remove_connection: 0.02
      activation: 0.03
      max_weight: 8.0
      perturb_power: 0.2
      replace_power: 1.0
      replace_rate: 0.2
      hidden_activations:
      - tanh
      - step
      - gauss
      - sine
      - linear
      slope_range:
      - 0.05
      - 6.0
      initial_mutations: 5
    body:
      max_modules: 10
    brain:
      weight_scale: 3.0
      output_scale: 2.0
