format: 3
body:
  core:
    front:
      type: hinge
      rotation: 1
      attachment:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          rotation: 1
    left:
      type: hinge
      rotation: 1
      attachment:
        type: hinge
    back:
      type: hinge
      rotation: 1
      attachment:
        type: hinge
    right:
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
        - w_yx: -0.1970492743245946
          w_xy: 0.9759438814829305
          w_out: 1.4292922858658441
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.5849227263712248
          w_xy: 0.5037005873993989
          w_out: 1.997652686623064
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.9924598101680956
          w_xy: -0.2909837387755175
          w_out: 1.2872272170669627
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.6303341347122239
          w_xy: -0.9653932821064013
          w_out: -0.6148424321827832
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.3358314081447546
          w_xy: 0.9971401572679237
          w_out: 1.2135191141530046
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.9627462919803239
          w_xy: 0.14381889195188235
          w_out: -1.5027535237599658
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.4563147698801714
          w_xy: -0.6278693687174898
          w_out: -1.9895066823087295
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.97806816647221
          w_xy: -0.5874916175240162
          w_out: 0.7167183381695622
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.9916040300831926
          w_xy: 0.2844760439402421
          w_out: -1.297598630707315
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -0.17731810906672835
        - from: 1
          to: 0
          weight: -0.24563703614784638
        - from: 0
          to: 2
          weight: 0.526831686335304
        - from: 2
          to: 0
          weight: 0.6401556756886648
        - from: 0
          to: 3
          weight: 0.4275427031560767
        - from: 3
          to: 0
          weight: -0.42463441740597063
        - from: 0
          to: 5
          weight: -0.8143238084126083
        - from: 5
          to: 0
          weight: -0.8872714149571388
        - from: 0
          to: 7
          weight: 0.6504203650355279
        - from: 7
          to: 0
          weight: -0.7520617226663411
        - from: 1
          to: 2
          weight: -0.8422226785640453
        - from: 2
          to: 1
          weight: -0.8778281686404094
        - from: 3
          to: 4
          weight: 0.5216647271828992
        - from: 4
          to: 3
          weight: -0.45793438982139106
        - from: 3
          to: 5
          weight: -0.9290268309097102
        - from: 5
          to: 3
          weight: 0.9722867613639035
        - from: 3
          to: 7
          weight: 0.8124537518085898
        - from: 7
          to: 3
          weight: 0.8887496049434855
        - from: 5
          to: 6
          weight: 0.7958277198750191
        - from: 6
          to: 5
          weight: 0.7515820714385618
        - from: 5
          to: 7
          weight: 0.9995382729565851
        - from: 7
          to: 5
          weight: -0.9994354297849826
        - from: 7
          to: 8
          weight: 0.9970646887583108
        - from: 8
          to: 7
          weight: -0.9999938472230276
      steering: 1.0
    rotate:
      weights:
        oscillators:
        - w_yx: 0.8422098755911438
          w_xy: -0.998866890076544
          w_out: -0.5159177783454262
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.9992739881317874
          w_xy: 0.8370491542725925
          w_out: -0.5342542506125167
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.8808167321805898
          w_xy: -0.444438931904178
          w_out: 1.4371208718448552
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.5280915192121037
          w_xy: -0.060647831358289536
          w_out: -1.9388924190120682
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.9999285249638358
          w_xy: -0.822456367407733
          w_out: 0.5844681870472328
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.061231824110645136
          w_xy: -0.5275945861104192
          w_out: -1.9391791321331204
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.5585110694648545
          w_xy: 0.02444447439131247
          w_out: 1.9198446366948518
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.997237616505748
          w_xy: -0.8563221690977231
          w_out: 0.4640761526071032
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.5800102097994966
          w_xy: 0.0017045805571584993
          w_out: -1.9045310956769608
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -0.9992739881317874
        - from: 1
          to: 0
          weight: 0.8422098755911438
        - from: 0
          to: 2
          weight: 0.8808167321805898
        - from: 2
          to: 0
          weight: 0.8422098755911438
        - from: 0
          to: 3
          weight: 0.982698965129256
        - from: 3
          to: 0
          weight: -0.9667152087321584
        - from: 0
          to: 5
          weight: -0.061231824110645136
        - from: 5
          to: 0
          weight: 0.8422098755911438
        - from: 0
          to: 7
          weight: -0.7290842596185461
        - from: 7
          to: 0
          weight: -0.17234501129729346
        - from: 1
          to: 2
          weight: 0.8808167321805898
        - from: 2
          to: 1
          weight: -0.9992739881317874
        - from: 3
          to: 4
          weight: -0.6673768557762523
        - from: 4
          to: 3
          weight: -0.2684731414921058
        - from: 3
          to: 5
          weight: -0.6938984889060791
        - from: 5
          to: 3
          weight: 0.982698965129256
        - from: 3
          to: 7
          weight: -0.011175945597167057
        - from: 7
          to: 3
          weight: -0.8009754175264089
        - from: 5
          to: 6
          weight: 0.5585110694648545
        - from: 6
          to: 5
          weight: -0.061231824110645136
        - from: 5
          to: 7
          weight: -0.7290842596185461
        - from: 7
          to: 5
          weight: 0.7767124490194312
        - from: 7
          to: 8
          weight: -0.20789062828863747
        - from: 8
          to: 7
          weight: -0.6196457087653916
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
  solver_iterations: 1
  pgs_iterations: 2
  friction: 1.0
  self_collision: true
  max_speed: 5.0
  max_penetration: 0.01
  refinements: 2
  refine: checkpoint
  prediction_distance: 0.005
  stabilization_iterations: 1
  ccd: false
  colliders: compound
provenance:
  body_individual: 11324
  body_phase1_objectives:
    follow: 0.4716336769672637
    rotation: 18.74451925930878
  evolve_generations: 300
  learn_generations: 200
  run: runs/paper-upright/seed-02
  seed: 2
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 29.010115974753457
      generation: 172
      individual: 23796
    follow:
      fitness: 1.0818168400452965
      generation: 20
      individual: 26252
  params:
    seed: 2
    evaluation:
      duration: 50.0
      sample_period: 0.2
      rotation: sum
      upright: 0.0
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
        solver_iterations: 1
        pgs_iterations: 2
        friction: 1.0
        self_collision: true
        max_speed: 5.0
        max_penetration: 0.01
        refinements: 2
        refine: checkpoint
        prediction_distance: 0.005
        stabilization_iterations: 1
        ccd: false
        colliders: compound
    evolve:
      population: 100
      offspring: 50
      generations: 300
      tournament: 2
    learn:
      population: 100
      offspring: 50
      generations: 200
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
      weight_scale: 1.0
      output_scale: 2.0
