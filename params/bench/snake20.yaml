# A straight 20-hinge snake (robot::body::standard::snake(20)): the long chain of issue 16's
# target (at most 1 CPU-s per 50 s, no guard rerun). Not in the default workload:
# target/release/trainer bench params/bench/snake20.yaml --physics dec15 --compare default --repeat 3
core:
  front:
    type: hinge
    attachment:
      type: brick
      front:
        type: hinge
        rotation: 1
        attachment:
          type: brick
          rotation: 3
          front:
            type: hinge
            attachment:
              type: brick
              front:
                type: hinge
                rotation: 1
                attachment:
                  type: brick
                  rotation: 3
                  front:
                    type: hinge
                    attachment:
                      type: brick
                      front:
                        type: hinge
                        rotation: 1
                        attachment:
                          type: brick
                          rotation: 3
                          front:
                            type: hinge
                            attachment:
                              type: brick
                              front:
                                type: hinge
                                rotation: 1
                                attachment:
                                  type: brick
                                  rotation: 3
                                  front:
                                    type: hinge
                                    attachment:
                                      type: brick
                                      front:
                                        type: hinge
                                        rotation: 1
                                        attachment:
                                          type: brick
                                          rotation: 3
                                          front:
                                            type: hinge
                                            attachment:
                                              type: brick
                                              front:
                                                type: hinge
                                                rotation: 1
                                                attachment:
                                                  type: brick
                                                  rotation: 3
                                                  front:
                                                    type: hinge
                                                    attachment:
                                                      type: brick
                                                      front:
                                                        type: hinge
                                                        rotation: 1
                                                        attachment:
                                                          type: brick
                                                          rotation: 3
                                                          front:
                                                            type: hinge
                                                            attachment:
                                                              type: brick
                                                              front:
                                                                type: hinge
                                                                rotation: 1
                                                                attachment:
                                                                  type: brick
                                                                  rotation: 3
                                                                  front:
                                                                    type: hinge
                                                                    attachment:
                                                                      type: brick
                                                                      front:
                                                                        type: hinge
                                                                        rotation: 1
                                                                        attachment:
                                                                          type: brick
                                                                          rotation: 3
                                                                          front:
                                                                            type: hinge
                                                                            attachment:
                                                                              type: brick
                                                                              front:
                                                                                type: hinge
                                                                                rotation: 1
                                                                                attachment:
                                                                                  type: brick
                                                                                  rotation: 3
