format: 2
body:
  core:
    front:
      type: hinge
      rotation: 1
      attachment:
        type: hinge
        attachment:
          type: hinge
    left:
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
        - w_yx: 0.9973315435290325
          w_xy: -0.8897723552763399
          w_out: 0.39820083210307006
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.5101401834718795
          w_xy: 0.011672577192051298
          w_out: 1.9318319417790484
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.5422991853448497
          w_xy: 0.9001840038738642
          w_out: 1.3249452217927318
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.6005745291304344
          w_xy: -0.9288291395014614
          w_out: -1.21524958597054
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.7828492974611813
          w_xy: -0.9922544541500314
          w_out: -0.7752504364785067
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.6588673395550362
          w_xy: 0.17144034699893637
          w_out: -1.8045304838982665
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.9671480361362832
          w_xy: 0.958247918826448
          w_out: -0.032949617565588084
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.13379194013397128
          w_xy: -0.6297372745669999
          w_out: -1.8360667094744796
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.12052450144748984
          w_xy: -0.4134159100016526
          w_out: -1.976730389904014
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -0.6241928855848282
        - from: 1
          to: 0
          weight: -0.9978438556165329
        - from: 0
          to: 2
          weight: -0.29138151857789796
        - from: 2
          to: 0
          weight: 0.9791768421975552
        - from: 0
          to: 3
          weight: -0.6529986934323351
        - from: 3
          to: 0
          weight: 0.28414080369360717
        - from: 0
          to: 5
          weight: -0.42757778901839827
        - from: 5
          to: 0
          weight: 0.9391767830656224
        - from: 0
          to: 7
          weight: 0.9807256203499645
        - from: 7
          to: 0
          weight: -0.1351166629665767
        - from: 1
          to: 2
          weight: 0.4208852206056143
        - from: 2
          to: 1
          weight: -0.3862821951133221
        - from: 3
          to: 4
          weight: 0.56073632193179
        - from: 4
          to: 3
          weight: -0.8430162209826054
        - from: 3
          to: 5
          weight: 0.791918823163733
        - from: 5
          to: 3
          weight: -0.8354975511788794
        - from: 3
          to: 7
          weight: 0.018383594266196547
        - from: 7
          to: 3
          weight: -0.7151218671316462
        - from: 5
          to: 6
          weight: 0.9930125418311208
        - from: 6
          to: 5
          weight: 0.7565769422627723
        - from: 5
          to: 7
          weight: 0.9967337901337568
        - from: 7
          to: 5
          weight: -0.8755262879544665
        - from: 7
          to: 8
          weight: -0.9806370881367186
        - from: 8
          to: 7
          weight: 0.9779299414322197
      steering: 1.0
    rotate:
      weights:
        oscillators:
        - w_yx: 0.6235249032700906
          w_xy: -0.8544757155934061
          w_out: 1.3216302458791658
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.7956485661897115
          w_xy: 0.9555073230850948
          w_out: -0.914801580718465
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.9195412910408011
          w_xy: -0.9986176114390602
          w_out: 0.45251911313853344
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.9994874807760991
          w_xy: -0.9274299188174415
          w_out: -0.4123538357403716
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.999929630713198
          w_xy: -0.942943250753265
          w_out: -0.3261080686426592
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.17861140127504915
          w_xy: -0.5062858858811604
          w_out: 1.8751374169320634
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.067208495953635
          w_xy: 0.280234371856366
          w_out: -1.9882632071882778
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.6816355521663631
          w_xy: 0.3882189431316708
          w_out: 1.679094614314128
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.9374363540877313
          w_xy: -0.9999907265952314
          w_out: 0.3579712488829276
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.6235249032700906
        - from: 1
          to: 0
          weight: -0.7956485661897115
        - from: 0
          to: 2
          weight: 0.6235249032700906
        - from: 2
          to: 0
          weight: 0.9195412910408011
        - from: 0
          to: 3
          weight: -0.6651957217763356
        - from: 3
          to: 0
          weight: 0.1373439984842947
        - from: 0
          to: 5
          weight: 0.6235249032700906
        - from: 5
          to: 0
          weight: 0.17861140127504915
        - from: 0
          to: 7
          weight: 0.875925141699275
        - from: 7
          to: 0
          weight: -0.8363538364611113
        - from: 1
          to: 2
          weight: -0.7956485661897115
        - from: 2
          to: 1
          weight: 0.9195412910408011
        - from: 3
          to: 4
          weight: 0.20044750902339065
        - from: 4
          to: 3
          weight: 0.18066298689402596
        - from: 3
          to: 5
          weight: 0.1373439984842947
        - from: 5
          to: 3
          weight: -0.9395878444547643
        - from: 3
          to: 7
          weight: -0.9530700546577463
        - from: 7
          to: 3
          weight: 0.39897746123293376
        - from: 5
          to: 6
          weight: 0.17861140127504915
        - from: 6
          to: 5
          weight: 0.067208495953635
        - from: 5
          to: 7
          weight: 0.9999521968405592
        - from: 7
          to: 5
          weight: -0.8363538364611113
        - from: 7
          to: 8
          weight: 0.6059850673012207
        - from: 8
          to: 7
          weight: -0.18473966876543252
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
  body_individual: 2165
  body_phase1_objectives:
    follow: 0.9014738264416536
    rotation: 11.071959000852317
  evolve_generations: 300
  learn_generations: 200
  run: runs/paper_beyblade
  seed: 1
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 32.912246172023146
      generation: 180
      individual: 36134
    follow:
      fitness: 1.824736563945624
      generation: 182
      individual: 46327
  params:
    seed: 1
    evaluation:
      duration: 50.0
      sample_period: 0.2
      rotation: sum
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
