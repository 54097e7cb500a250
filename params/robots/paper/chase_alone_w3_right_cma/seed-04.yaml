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
        - w_yx: 4.71495419834632
          w_xy: -9.586910542362267
          w_out: -3.84327836131041
          bias_x: -4.184016716581382
          bias_y: 1.8651585201559235
        - w_yx: 2.44231562928633
          w_xy: -0.36437672236484847
          w_out: 3.6184908817115486
          bias_x: 9.224184259485872
          bias_y: 5.105197988324962
        - w_yx: 1.0185486673706912
          w_xy: 1.0748724399074558
          w_out: 5.746428211266133
          bias_x: 1.6039052815465975
          bias_y: -8.897220491960386
        - w_yx: 2.5098763442596494
          w_xy: -3.85569743809018
          w_out: 4.103639010838551
          bias_x: -0.3213254361594152
          bias_y: -2.708214986549699
        - w_yx: 0.12580175308529284
          w_xy: 3.8848211343660988
          w_out: 0.08400325072750087
          bias_x: -4.080143682032008
          bias_y: -7.715168494615035
        - w_yx: -1.5181326204422265
          w_xy: -4.44134468345734
          w_out: 8.588410601782709
          bias_x: 5.92220265195067
          bias_y: 8.480909330281085
        - w_yx: -2.853223485011444
          w_xy: -7.7563626795315805
          w_out: 7.332104593568303
          bias_x: -4.123167714789641
          bias_y: 3.74569847888058
        - w_yx: 2.2906079809440874
          w_xy: 6.782004544352102
          w_out: -4.58821158500651
          bias_x: -12.88784965199237
          bias_y: -3.215540717336428
        couplings:
        - from: 0
          to: 1
          weight: -8.261201623259627
        - from: 1
          to: 0
          weight: -6.913542121986237
        - from: 0
          to: 2
          weight: -0.1695619690672019
        - from: 2
          to: 0
          weight: 2.2142428352364756
        - from: 0
          to: 3
          weight: -5.5994035392422985
        - from: 3
          to: 0
          weight: 8.159299980631328
        - from: 0
          to: 6
          weight: 3.3656938797935285
        - from: 6
          to: 0
          weight: 4.585583257435838
        - from: 1
          to: 2
          weight: -5.823759494342562
        - from: 2
          to: 1
          weight: 0.4113244229157338
        - from: 3
          to: 4
          weight: -4.118527015165045
        - from: 4
          to: 3
          weight: 9.251268266258432
        - from: 3
          to: 5
          weight: 0.9416630483489876
        - from: 5
          to: 3
          weight: -9.327691641385469
        - from: 3
          to: 6
          weight: 5.828650442009531
        - from: 6
          to: 3
          weight: 2.9582646456494546
        - from: 4
          to: 5
          weight: -11.293583563968475
        - from: 5
          to: 4
          weight: -3.9261068828678263
        - from: 6
          to: 7
          weight: -8.396211913489799
        - from: 7
          to: 6
          weight: -3.044614347823819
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
    evaluation: 2073
    evaluations: 2096
    fitness: 0.9483026273855832
    generation: 129
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 5
      spread: 1.2
    run: runs/right-cma/paper-chase-alone-w3/seed-04
    search: cma
    seed: 4
    task: right
    tool: multibrain trainer 0.1.0
