format: 4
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
          type: brick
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
        - w_yx: 2.3915212752084676
          w_xy: -2.987007891452144
          w_out: 0.5479971396446417
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.5054313929037093
          w_xy: -2.9622081988901625
          w_out: 0.42034930140925764
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.608499563735109
          w_xy: -2.9245899138961677
          w_out: 0.2908824531610502
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.0472622647021383
          w_xy: 2.9907778505547897
          w_out: -0.8682711385167632
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.8043953014463265
          w_xy: -2.9492682572798943
          w_out: 1.0535704547162665
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.5413739779495055
          w_xy: 2.8748165393735703
          w_out: -1.2271018182578222
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.133191711534953
          w_xy: -2.9977781640657706
          w_out: 0.7956365265621993
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.9898901550389616
          w_xy: -2.9837021370845043
          w_out: 0.9145564461900074
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.8873500368779033
        - from: 1
          to: 0
          weight: -2.405439956035564
        - from: 0
          to: 2
          weight: -2.9965954431523163
        - from: 2
          to: 0
          weight: -1.052177581389183
        - from: 0
          to: 3
          weight: -0.5256305740813512
        - from: 3
          to: 0
          weight: -2.884000784839319
        - from: 0
          to: 6
          weight: -0.6744554475813275
        - from: 6
          to: 0
          weight: -2.989436458995207
        - from: 1
          to: 2
          weight: 0.6970140221893439
        - from: 2
          to: 1
          weight: -2.28236874352353
        - from: 3
          to: 4
          weight: -2.9999998891005593
        - from: 4
          to: 3
          weight: -0.5213353301399766
        - from: 3
          to: 5
          weight: -2.046069447551206
        - from: 5
          to: 3
          weight: 2.6741657602368716
        - from: 3
          to: 6
          weight: 2.7431053012741584
        - from: 6
          to: 3
          weight: -1.1353860457480776
        - from: 4
          to: 5
          weight: 2.983331590768374
        - from: 5
          to: 4
          weight: 0.8302222883777362
        - from: 6
          to: 7
          weight: -2.7102951475516073
        - from: 7
          to: 6
          weight: 1.4321106434892896
      steering: 1.0
    right:
      weights:
        oscillators:
        - w_yx: 1.9996625139738566
          w_xy: 1.2058722700157114
          w_out: 1.08198228632022
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.643868276562858
          w_xy: 2.95350369672773
          w_out: 1.889312621187074
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.7562959022769944
          w_xy: 0.18311065193554704
          w_out: -0.19347045951490296
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.3242158517698507
          w_xy: 1.2347935182506058
          w_out: 0.5262212505053475
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.133037415929953
          w_xy: 0.21391433271146565
          w_out: 0.45464424215176474
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.3176747968333746
          w_xy: -1.6111530576846773
          w_out: -1.3261194874009017
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.800771347572075
          w_xy: -2.3281569931053556
          w_out: -1.7311961923283248
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.3863052814559971
          w_xy: 1.291509402429182
          w_out: 0.5663222800634664
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 2.9073208684400553
        - from: 1
          to: 0
          weight: 2.4790188877509807
        - from: 0
          to: 2
          weight: 0.6872964434900779
        - from: 2
          to: 0
          weight: 2.8127105184505345
        - from: 0
          to: 3
          weight: -0.6948308814673116
        - from: 3
          to: 0
          weight: -2.2637638608278645
        - from: 0
          to: 6
          weight: -2.9786019124760403
        - from: 6
          to: 0
          weight: 0.7235256795383298
        - from: 1
          to: 2
          weight: -0.035543994703832384
        - from: 2
          to: 1
          weight: 2.225064551566277
        - from: 3
          to: 4
          weight: -0.056514365091302025
        - from: 4
          to: 3
          weight: 0.7717224368020722
        - from: 3
          to: 5
          weight: -0.4363325292315844
        - from: 5
          to: 3
          weight: -1.7640754956205067
        - from: 3
          to: 6
          weight: 2.910442427111932
        - from: 6
          to: 3
          weight: -1.977551202476624
        - from: 4
          to: 5
          weight: 1.4760669581361325
        - from: 5
          to: 4
          weight: -2.057477366094793
        - from: 6
          to: 7
          weight: -0.3408814212925013
        - from: 7
          to: 6
          weight: -2.4598181214776305
    rotate:
      weights:
        oscillators:
        - w_yx: 2.95638539568303
          w_xy: -1.4626758901459487
          w_out: -1.155737985531609
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.888282088272305
          w_xy: -2.7866433690296093
          w_out: 1.4688319477787413
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.726301517615196
          w_xy: 0.7408762258237753
          w_out: 1.5361965754736626
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.557176017925779
          w_xy: 0.38819787276588036
          w_out: 1.6782181695013352
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.592222897123079
          w_xy: -2.8041964149991916
          w_out: 0.16401170751611593
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.20177862008371789
          w_xy: 2.2005248501961305
          w_out: -1.8587505556366684
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.9881195426370883
          w_xy: 2.0863417421645263
          w_out: 0.6977386530994483
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.6514706180580785
          w_xy: -1.867372620520726
          w_out: 1.9489216608943312
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 2.5913828906319045
        - from: 1
          to: 0
          weight: -0.1700624252122815
        - from: 0
          to: 2
          weight: 1.8990267990992815
        - from: 2
          to: 0
          weight: -2.8796915622893446
        - from: 0
          to: 3
          weight: 0.6941432499554205
        - from: 3
          to: 0
          weight: 1.4052073435028714
        - from: 0
          to: 6
          weight: 2.567072681534863
        - from: 6
          to: 0
          weight: -2.4318152268662443
        - from: 1
          to: 2
          weight: 1.8344153463478903
        - from: 2
          to: 1
          weight: -2.9919755459436947
        - from: 3
          to: 4
          weight: -2.447198827408716
        - from: 4
          to: 3
          weight: 2.4070633153320253
        - from: 3
          to: 5
          weight: 0.7303952254512659
        - from: 5
          to: 3
          weight: -2.237762578662884
        - from: 3
          to: 6
          weight: -0.6756208530952859
        - from: 6
          to: 3
          weight: -1.9058687188925894
        - from: 4
          to: 5
          weight: -0.46795207527695487
        - from: 5
          to: 4
          weight: -2.716582923243669
        - from: 6
          to: 7
          weight: -2.7060938460591553
        - from: 7
          to: 6
          weight: 0.41392835226596625
  tree:
    initial: rotate
    transitions:
    - from: any
      to: right
      when:
        tilt_above: 1.75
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
    - from: right
      to: rotate
      when:
        held_for:
          seconds: 1.0
          when:
            tilt_below: 0.6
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
  body_individual: 13618
  body_phase1_objectives:
    follow: 1.3650483298456197
    rotation: 19.582293933765804
  evolve_generations: 300
  learn_generations: 200
  run: runs/paper-chase-alone-w3/seed-04
  seed: 4
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 63.04062007151418
      generation: 146
      individual: 22453
    follow:
      fitness: 1.3844503706159899
      generation: 157
      individual: 33111
  params:
    seed: 4
    evaluation:
      duration: 50.0
      sample_period: 0.2
      rotation: net
      heading: camera
      upright: 0.0
      target:
      - 5.0
      - 0.0
      steering: 1.0
      follow:
        p1: 0.01
        epsilon: 1e-6
        penalise_retreat: true
      chase_target:
      - -5.0
      - 0.0
      follow_alone: true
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
      weight_scale: 3.0
      output_scale: 2.0
  extended:
    fitness: 0.9056197334143539
    generation: 22
    individual: 1163
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 5
      spread: 1.2
    run: /work/wide/paper/seed-04/run
    seed: 4
    task: right
    tool: multibrain trainer 0.1.0
