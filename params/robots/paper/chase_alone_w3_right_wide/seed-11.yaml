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
          rotation: 1
    left:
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
        - w_yx: -2.73582573916623
          w_xy: 2.4040283471103976
          w_out: 1.0145710229811706
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.663846799218054
          w_xy: 2.3014970687410163
          w_out: 1.1079940515782494
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.583774883876851
          w_xy: 2.1919736618641283
          w_out: 1.1980509073917895
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.9632374274313458
          w_xy: -1.55608623922525
          w_out: 1.8128148076392883
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.8546552336892685
          w_xy: 2.5868907150725233
          w_out: 0.818771117783041
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.9011447749448127
          w_xy: 2.6666662544569517
          w_out: 0.7169890966425936
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.1916669723503244
          w_xy: 1.760017417175325
          w_out: -1.7379036304205515
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.7022568687784463
          w_xy: -2.3556442899652206
          w_out: -1.059872943803906
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.4121623624239
          w_xy: -1.952230345780165
          w_out: 1.6514214381195245
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.5906474002806207
        - from: 1
          to: 0
          weight: 2.6721389504683217
        - from: 0
          to: 2
          weight: 2.048508783604267
        - from: 2
          to: 0
          weight: -0.6084161664688821
        - from: 0
          to: 3
          weight: 1.8839997827366417
        - from: 3
          to: 0
          weight: -2.9925069813772054
        - from: 0
          to: 4
          weight: -0.2814968061929695
        - from: 4
          to: 0
          weight: 1.794920641127319
        - from: 0
          to: 6
          weight: 2.960620395188151
        - from: 6
          to: 0
          weight: 2.5138206914664094
        - from: 1
          to: 2
          weight: 0.42769196600089365
        - from: 2
          to: 1
          weight: 2.7432166918451495
        - from: 3
          to: 4
          weight: 0.7658513643530898
        - from: 4
          to: 3
          weight: 1.8705520897503707
        - from: 3
          to: 6
          weight: 2.6118860700933233
        - from: 6
          to: 3
          weight: 0.9468941149148287
        - from: 4
          to: 5
          weight: 2.411183066922507
        - from: 5
          to: 4
          weight: 1.0667955646171292
        - from: 4
          to: 6
          weight: -0.16903973461057845
        - from: 6
          to: 4
          weight: -2.3613714520817695
        - from: 6
          to: 7
          weight: -2.0954870661751674
        - from: 7
          to: 6
          weight: 2.9892978202497216
        - from: 6
          to: 8
          weight: -2.72351309945236
        - from: 8
          to: 6
          weight: -0.711658236890439
        - from: 7
          to: 8
          weight: 2.059562853867603
        - from: 8
          to: 7
          weight: 0.37492460319503107
      steering: 1.0
    right:
      weights:
        oscillators:
        - w_yx: -2.8711738218412046
          w_xy: -2.79027447750421
          w_out: -1.8887372976177896
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.586935681425939
          w_xy: 2.453787066181138
          w_out: 1.6816546856847034
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.158241087154031
          w_xy: -1.980278320835402
          w_out: -1.3806671984779069
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.390665177231753
          w_xy: -2.2341524288321866
          w_out: -1.5429029897283244
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.95174531305481
          w_xy: -2.985727054538534
          w_out: -1.9808227367447955
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.7435794905701716
          w_xy: 2.8337779998544974
          w_out: 1.8606834430566113
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.5821033486870872
          w_xy: -2.6985484998256677
          w_out: -1.7616983454875934
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.2920099111223793
          w_xy: 1.5094776127904694
          w_out: 0.9346149069023366
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.43696570517864053
          w_xy: 0.1923469441292398
          w_out: 0.20994738620996967
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 2.9801569225998783
        - from: 1
          to: 0
          weight: -2.2750505382750363
        - from: 0
          to: 2
          weight: -2.9938658475777924
        - from: 2
          to: 0
          weight: -1.291046912538557
        - from: 0
          to: 3
          weight: 1.556432486792552
        - from: 3
          to: 0
          weight: 2.9897843596639286
        - from: 0
          to: 4
          weight: -2.3842561242687346
        - from: 4
          to: 0
          weight: -2.576698768837545
        - from: 0
          to: 6
          weight: 2.9906384699421977
        - from: 6
          to: 0
          weight: 2.961196871859674
        - from: 1
          to: 2
          weight: -2.816117741736936
        - from: 2
          to: 1
          weight: 1.7526598437044956
        - from: 3
          to: 4
          weight: 2.886843632786301
        - from: 4
          to: 3
          weight: 2.9439891989548084
        - from: 3
          to: 6
          weight: -2.693874954025074
        - from: 6
          to: 3
          weight: -2.52536847444504
        - from: 4
          to: 5
          weight: 2.999999527189867
        - from: 5
          to: 4
          weight: -2.4836048933884003
        - from: 4
          to: 6
          weight: 1.8392973786375961
        - from: 6
          to: 4
          weight: 2.9419351935076317
        - from: 6
          to: 7
          weight: -1.3972086293829906
        - from: 7
          to: 6
          weight: 2.5202125657594516
        - from: 6
          to: 8
          weight: 0.20298218488804176
        - from: 8
          to: 6
          weight: -2.4544434163308644
        - from: 7
          to: 8
          weight: -0.32022033929661287
        - from: 8
          to: 7
          weight: -1.1848229129736858
    rotate:
      weights:
        oscillators:
        - w_yx: 2.4909810576899405
          w_xy: -2.968929760009348
          w_out: -0.7187054762795972
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.953283145507813
          w_xy: 2.891034298167276
          w_out: -0.093605416770936
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.915656282257194
          w_xy: -2.3237473106991438
          w_out: 0.8900708742452023
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.7635317347261658
          w_xy: -1.9427241334875642
          w_out: -1.77318618183154
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.45100229942412196
          w_xy: -1.6888776846165259
          w_out: -1.86142950900815
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.7813487146020557
          w_xy: 0.5476161405067983
          w_out: 1.998403415502006
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.299278836223894
          w_xy: -2.9063793953795196
          w_out: -0.9129149099058796
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.7752073200371963
          w_xy: 2.9950459677976298
          w_out: 0.33057781991368634
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9900127669493832
          w_xy: -2.801904585500748
          w_out: 0.2828637874400617
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -2.578580521021328
        - from: 1
          to: 0
          weight: 0.7901654058824097
        - from: 0
          to: 2
          weight: -0.2792314681827108
        - from: 2
          to: 0
          weight: -1.2957808174957746
        - from: 0
          to: 3
          weight: 1.3843837905513505
        - from: 3
          to: 0
          weight: -2.96813462018677
        - from: 0
          to: 4
          weight: -2.870074700323256
        - from: 4
          to: 0
          weight: 2.0130429372567153
        - from: 0
          to: 6
          weight: -0.5486534566267391
        - from: 6
          to: 0
          weight: -2.98553582801872
        - from: 1
          to: 2
          weight: 1.7429813124478577
        - from: 2
          to: 1
          weight: -1.888540791294906
        - from: 3
          to: 4
          weight: 1.5383740943872435
        - from: 4
          to: 3
          weight: -2.434440960150579
        - from: 3
          to: 6
          weight: 2.3884447356744403
        - from: 6
          to: 3
          weight: 0.6244924735336852
        - from: 4
          to: 5
          weight: 2.485878449169423
        - from: 5
          to: 4
          weight: 2.281470084868461
        - from: 4
          to: 6
          weight: -2.9976663528398806
        - from: 6
          to: 4
          weight: 1.6592909006175762
        - from: 6
          to: 7
          weight: 2.801560022313896
        - from: 7
          to: 6
          weight: -2.252725925644288
        - from: 6
          to: 8
          weight: 2.99826859159059
        - from: 8
          to: 6
          weight: 2.204894683573867
        - from: 7
          to: 8
          weight: -2.9949904476684304
        - from: 8
          to: 7
          weight: 2.7472797990618028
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
  body_individual: 2880
  body_phase1_objectives:
    follow: 0.3677569447135771
    rotation: 31.133046436475812
  evolve_generations: 300
  learn_generations: 200
  run: runs/paper-sweep/seed-11
  seed: 11
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 83.83054783108548
      generation: 101
      individual: 20241
    follow:
      fitness: 0.8302064945576638
      generation: 67
      individual: 28619
  params:
    seed: 11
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
    fitness: -0.5128939666122172
    generation: 6
    individual: 355
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 5
      spread: 1.2
    run: runs/right/paper/seed-11
    seed: 11
    task: right
    tool: multibrain trainer 0.1.0
