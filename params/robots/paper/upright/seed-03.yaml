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
    left:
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
        - w_yx: 0.9530115500841445
          w_xy: -0.37937432258128023
          w_out: 0.8463619517249681
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.014044851269026616
          w_xy: -0.9954532979573663
          w_out: -1.489444518029867
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.9611440576484527
          w_xy: -0.19703131678685754
          w_out: -1.7088074541709732
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.35947361395001065
          w_xy: -0.9592802150715697
          w_out: -0.8849730478488288
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.9727711295524564
          w_xy: 0.3100492228128663
          w_out: -0.9778002185818919
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.7416272843342178
          w_xy: 0.6083287246540455
          w_out: 1.9917664818998335
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.9999999945805055
          w_xy: 0.08115673251263875
          w_out: -1.355689518266512
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.5660467548098617
          w_xy: -0.8676440935175045
          w_out: -0.4449859597412235
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.3592793037035445
          w_xy: 0.9009485764747539
          w_out: 1.8593788498160144
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.8377067343617376
        - from: 1
          to: 0
          weight: 0.25312668515295317
        - from: 0
          to: 2
          weight: 0.6617227858445924
        - from: 2
          to: 0
          weight: -0.6825198635644429
        - from: 0
          to: 3
          weight: 0.7080050221131685
        - from: 3
          to: 0
          weight: -0.6625312529468094
        - from: 0
          to: 6
          weight: 0.6526236452634929
        - from: 6
          to: 0
          weight: -0.8514309570936309
        - from: 1
          to: 2
          weight: -0.2801990514798029
        - from: 2
          to: 1
          weight: -0.852715090767866
        - from: 3
          to: 4
          weight: 0.928236753054727
        - from: 4
          to: 3
          weight: -0.49250094081173135
        - from: 3
          to: 5
          weight: 0.9044154135007285
        - from: 5
          to: 3
          weight: 0.6148678115188386
        - from: 3
          to: 6
          weight: -0.9569129293242106
        - from: 6
          to: 3
          weight: 0.07312381718127363
        - from: 4
          to: 5
          weight: -0.8320261831317477
        - from: 5
          to: 4
          weight: 0.9962493351564263
        - from: 6
          to: 7
          weight: -0.6808772582578744
        - from: 7
          to: 6
          weight: 0.9891924928650088
        - from: 6
          to: 8
          weight: 0.07291615210079044
        - from: 8
          to: 6
          weight: -0.9569733707345722
        - from: 7
          to: 8
          weight: -0.21846209453299634
        - from: 8
          to: 7
          weight: -0.43896385525237874
      steering: 1.0
    rotate:
      weights:
        oscillators:
        - w_yx: 0.7908207397511678
          w_xy: -0.7465600407180893
          w_out: -1.278132473830079
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.9296155412814863
          w_xy: 0.9528945275320976
          w_out: -0.6722358420619206
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.15664485981823775
          w_xy: -0.22463153769510627
          w_out: 1.9632762852956644
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.737227063516532
          w_xy: -0.688692901662861
          w_out: -1.4015388303953624
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.9778126608348051
          w_xy: 0.9899671453658081
          w_out: -0.35098951713641874
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.3957350801368959
          w_xy: -0.4583522779347839
          w_out: 1.8082198355229284
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.8804500452340772
          w_xy: 0.911156810367287
          w_out: -0.8867305429066391
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.8965411886075301
          w_xy: -0.8637306352678763
          w_out: -0.9474824081834811
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.15834528602210352
          w_xy: 0.0896219187982513
          w_out: 1.984549934335876
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.8137862603111111
        - from: 1
          to: 0
          weight: -0.9431078909080328
        - from: 0
          to: 2
          weight: 0.8355463931322331
        - from: 2
          to: 0
          weight: 0.2321333458695465
        - from: 0
          to: 3
          weight: 0.6787594249562013
        - from: 3
          to: 0
          weight: 0.8387773746654902
        - from: 0
          to: 6
          weight: 0.8421445845711749
        - from: 6
          to: 0
          weight: -0.9191470469188907
        - from: 1
          to: 2
          weight: -0.9147462365133642
        - from: 2
          to: 1
          weight: 0.19453317501332484
        - from: 3
          to: 4
          weight: 0.6452641643962855
        - from: 4
          to: 3
          weight: -0.943209863447444
        - from: 3
          to: 5
          weight: 0.5428114518981924
        - from: 5
          to: 3
          weight: 0.15111111648530962
        - from: 3
          to: 6
          weight: 0.8838982311734895
        - from: 6
          to: 3
          weight: -0.9716201907126638
        - from: 4
          to: 5
          weight: -0.9965195307918113
        - from: 5
          to: 4
          weight: 0.2756637787593356
        - from: 6
          to: 7
          weight: -0.8129630481508613
        - from: 7
          to: 6
          weight: 0.8328906207669122
        - from: 6
          to: 8
          weight: -0.7322600209070894
        - from: 8
          to: 6
          weight: 0.09601323337931013
        - from: 7
          to: 8
          weight: 0.9456170283399412
        - from: 8
          to: 7
          weight: -0.03142142941740052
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
  body_individual: 14340
  body_phase1_objectives:
    follow: 0.926566125767585
    rotation: 11.706751923916297
  evolve_generations: 300
  learn_generations: 200
  run: runs/paper-upright/seed-03
  seed: 3
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 27.9822405103177
      generation: 20
      individual: 16175
    follow:
      fitness: 0.42054923336162464
      generation: 71
      individual: 28800
  params:
    seed: 3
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
