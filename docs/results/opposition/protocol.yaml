seed: 103
trials:
- name: cube-back-0
  object:
    shape: cube
    mass: 0.1907074547253264
    friction: 0.7243182226260476
  sensor_noise: 0.7730145921414577
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.430169953521478
    onset: 0.5
    duration: 1.588600890862391
    rise: 0.7161071873560594
    off_axis_deg: 5.781796742684793
    tremor: 0.05292573913170318
  label: back
  faults: []
- name: cube-back-1
  object:
    shape: cube
    mass: 0.36558309363315855
    friction: 0.9386800031195531
  sensor_noise: 1.2221099056132165
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.7558563835927576
    onset: 0.5
    duration: 2.115900873610382
    rise: 0.6439898866048578
    off_axis_deg: 6.189180854118542
    tremor: 0.00894460956200927
  label: back
  faults: []
- name: cube-back-2
  object:
    shape: cube
    mass: 0.16395772473195835
    friction: 0.5558710227115243
  sensor_noise: 1.8831741734591598
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.7852470684185575
    onset: 0.5
    duration: 1.4150319482192715
    rise: 0.5893037684733353
    off_axis_deg: 16.93674960400636
    tremor: 0.029685238346817817
  label: back
  faults: []
- name: cube-back-3
  object:
    shape: cube
    mass: 0.14419009298015067
    friction: 0.9065778035865371
  sensor_noise: 0.7443144892019024
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.0871987605336382
    onset: 0.5
    duration: 1.048893803829437
    rise: 0.24291143752506314
    off_axis_deg: 12.362637401518406
    tremor: 0.026391832370864652
  label: back
  faults: []
- name: cube-back-4
  object:
    shape: cube
    mass: 0.16549991869627584
    friction: 0.9593387010618447
  sensor_noise: 1.4457016214755285
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.5137016599024182
    onset: 0.5
    duration: 1.6144120183816235
    rise: 0.3450133680860267
    off_axis_deg: 5.601554484582114
    tremor: 0.06772673386360194
  label: back
  faults: []
- name: cube-back-5
  object:
    shape: cube
    mass: 0.2800377830599805
    friction: 1.4826930065018482
  sensor_noise: 0.771947543511806
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.6339973413442457
    onset: 0.5
    duration: 1.7592511273651126
    rise: 0.2755810358932044
    off_axis_deg: 13.63876675799606
    tremor: 0.04781799965634675
  label: back
  faults: []
- name: cube-back-6
  object:
    shape: cube
    mass: 0.20393270881084402
    friction: 0.6510237396813879
  sensor_noise: 0.5292956016228985
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.8668440422780144
    onset: 0.5
    duration: 2.1733685087387387
    rise: 0.6810002915865387
    off_axis_deg: 0.3059786429207412
    tremor: 0.06833329682094907
  label: back
  faults: []
- name: cube-back-7
  object:
    shape: cube
    mass: 0.12398861626100782
    friction: 1.4871970764212998
  sensor_noise: 0.7268443545445886
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.8584708167051147
    onset: 0.5
    duration: 1.4996158915029851
    rise: 0.3359085752246419
    off_axis_deg: 3.2777217293011285
    tremor: 0.05793306200744516
  label: back
  faults: []
- name: cube-back-8
  object:
    shape: cube
    mass: 0.4583141343430333
    friction: 0.5786501904455266
  sensor_noise: 0.7594353853767684
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.240360743965466
    onset: 0.5
    duration: 1.9357198164736231
    rise: 0.6604214480851294
    off_axis_deg: 14.782574243826614
    tremor: 0.07177676650297482
  label: back
  faults: []
- name: cube-back-9
  object:
    shape: cube
    mass: 0.2932941209093884
    friction: 0.8701313409789313
  sensor_noise: 0.6395859607083794
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.6113311434148092
    onset: 0.5
    duration: 1.5214442657669531
    rise: 0.36098122319177656
    off_axis_deg: 0.5229683061237544
    tremor: 0.060571482547263716
  label: back
  faults: []
- name: cube-back-10
  object:
    shape: cube
    mass: 0.4959087035361306
    friction: 0.6455680303429785
  sensor_noise: 1.4782082228022437
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.8905710004775318
    onset: 0.5
    duration: 2.1741278623947644
    rise: 0.736697561609394
    off_axis_deg: 14.50976899096129
    tremor: 0.060545463013964754
  label: back
  faults: []
- name: cube-back-11
  object:
    shape: cube
    mass: 0.16475763032313304
    friction: 1.2040276141372752
  sensor_noise: 1.6900920859376143
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.2597900003548688
    onset: 0.5
    duration: 1.6069731036904713
    rise: 0.7380780871374906
    off_axis_deg: 12.8829374587004
    tremor: 0.03203701829892623
  label: back
  faults: []
- name: cube-back-12
  object:
    shape: cube
    mass: 0.4459357916094984
    friction: 0.8480124843635729
  sensor_noise: 1.411555559556916
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.5110980936679588
    onset: 0.5
    duration: 1.8371653496558817
    rise: 0.5251448520604289
    off_axis_deg: 9.096132732443891
    tremor: 0.042339594560867194
  label: back
  faults: []
- name: cube-back-13
  object:
    shape: cube
    mass: 0.2433256716893894
    friction: 0.5290169618488647
  sensor_noise: 0.6736168569595435
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.655056348607351
    onset: 0.5
    duration: 1.5983593523380113
    rise: 0.5061553432827048
    off_axis_deg: 4.342359710998873
    tremor: 0.04580745607641906
  label: back
  faults: []
- name: cube-back-14
  object:
    shape: cube
    mass: 0.24864320696887116
    friction: 1.0098243732372185
  sensor_noise: 1.4249804071082068
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.868411057014725
    onset: 0.5
    duration: 2.0203868234824833
    rise: 0.78638044196224
    off_axis_deg: 13.982071034100372
    tremor: 0.021442129420934118
  label: back
  faults: []
- name: cube-back-15
  object:
    shape: cube
    mass: 0.39077071341731806
    friction: 0.753337228895705
  sensor_noise: 1.503292911398349
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.214015458301841
    onset: 0.5
    duration: 1.3778167280488436
    rise: 0.3333112011146936
    off_axis_deg: 18.307514776252944
    tremor: 0.06384343364580118
  label: back
  faults: []
- name: cube-front-0
  object:
    shape: cube
    mass: 0.4731453890286916
    friction: 1.2657629210483026
  sensor_noise: 1.0453324437270333
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.60981300786667
    onset: 0.5
    duration: 1.1500857534763476
    rise: 0.3138284152882521
    off_axis_deg: 19.175986548569345
    tremor: 0.012862284135712426
  label: front
  faults: []
- name: cube-front-1
  object:
    shape: cube
    mass: 0.316783591462333
    friction: 1.014209026362618
  sensor_noise: 1.5381686517154534
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.5093052735171484
    onset: 0.5
    duration: 1.4952518944231785
    rise: 0.2874930982386532
    off_axis_deg: 15.967648178063502
    tremor: 0.04667426233431219
  label: front
  faults: []
- name: cube-front-2
  object:
    shape: cube
    mass: 0.35327547041954666
    friction: 0.7611541831025618
  sensor_noise: 1.1230156093029438
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.4052409442240603
    onset: 0.5
    duration: 1.928690906302449
    rise: 0.5721891357677057
    off_axis_deg: 17.030135366864087
    tremor: 0.0010905494694321229
  label: front
  faults: []
- name: cube-front-3
  object:
    shape: cube
    mass: 0.24520625594253315
    friction: 0.7264349990876066
  sensor_noise: 1.4537461955502815
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.147292820840708
    onset: 0.5
    duration: 1.779568758582335
    rise: 0.7437029547343399
    off_axis_deg: 8.516676709583233
    tremor: 0.04016755823441235
  label: front
  faults: []
- name: cube-front-4
  object:
    shape: cube
    mass: 0.2678859527264938
    friction: 0.9936544825326838
  sensor_noise: 1.7333477316343693
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.061765538833808
    onset: 0.5
    duration: 1.3299120706968584
    rise: 0.39755337137664
    off_axis_deg: 7.307182711521884
    tremor: 0.036976884542805
  label: front
  faults: []
- name: cube-front-5
  object:
    shape: cube
    mass: 0.47707012507723906
    friction: 1.2495516554928419
  sensor_noise: 0.8892813828566225
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.218774145724412
    onset: 0.5
    duration: 2.1661686704878695
    rise: 0.759429068195973
    off_axis_deg: 15.15443310896974
    tremor: 0.01162623354414568
  label: front
  faults: []
- name: cube-front-6
  object:
    shape: cube
    mass: 0.19338289283539284
    friction: 0.6111501956753641
  sensor_noise: 1.4677566561953495
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.0010278607323535
    onset: 0.5
    duration: 1.847143349814877
    rise: 0.6648464106950738
    off_axis_deg: 0.9354308118931542
    tremor: 0.035104722729775766
  label: front
  faults: []
- name: cube-front-7
  object:
    shape: cube
    mass: 0.06315032124582481
    friction: 0.6959700512585774
  sensor_noise: 1.4610884725073496
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.241031819507433
    onset: 0.5
    duration: 2.0353201355018316
    rise: 0.7664779672789057
    off_axis_deg: 8.14768273331045
    tremor: 0.009071349071758333
  label: front
  faults: []
- name: cube-front-8
  object:
    shape: cube
    mass: 0.43368159484030977
    friction: 1.2415854920672307
  sensor_noise: 1.5303037075005166
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.972701364377968
    onset: 0.5
    duration: 1.350354498958777
    rise: 0.33795146434503787
    off_axis_deg: 7.069566929317077
    tremor: 0.05210517409495695
  label: front
  faults: []
- name: cube-front-9
  object:
    shape: cube
    mass: 0.3580381138288951
    friction: 0.826524892943239
  sensor_noise: 1.585047986824905
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.564733884890774
    onset: 0.5
    duration: 1.4805412411586047
    rise: 0.3258124924807806
    off_axis_deg: 2.2105606137663103
    tremor: 0.02147601317707597
  label: front
  faults: []
- name: cube-front-10
  object:
    shape: cube
    mass: 0.2685031287500588
    friction: 0.818634556951838
  sensor_noise: 1.4763667606009503
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.830518924830619
    onset: 0.5
    duration: 1.83704087624259
    rise: 0.5289225714701784
    off_axis_deg: 4.641621573205821
    tremor: 0.019368729621780708
  label: front
  faults: []
- name: cube-front-11
  object:
    shape: cube
    mass: 0.4355882148206302
    friction: 0.912599623723464
  sensor_noise: 1.883613583864284
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.064281432834996
    onset: 0.5
    duration: 1.6109478015192926
    rise: 0.7780901873718991
    off_axis_deg: 6.165078869327363
    tremor: 0.06409953012018611
  label: front
  faults: []
- name: cube-front-12
  object:
    shape: cube
    mass: 0.13151541667346164
    friction: 1.472625143037437
  sensor_noise: 0.5183067709259475
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.2363480711264137
    onset: 0.5
    duration: 1.8703391327827716
    rise: 0.7234548025323633
    off_axis_deg: 10.185840415248123
    tremor: 0.004581458568626005
  label: front
  faults: []
- name: cube-front-13
  object:
    shape: cube
    mass: 0.3355081138615827
    friction: 1.0922793941597968
  sensor_noise: 1.8590664408029187
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.909128042714542
    onset: 0.5
    duration: 1.2467832216485624
    rise: 0.4130940090114391
    off_axis_deg: 19.530061368393476
    tremor: 0.07570820322078084
  label: front
  faults: []
- name: cube-front-14
  object:
    shape: cube
    mass: 0.26891850109799353
    friction: 1.4296016146324608
  sensor_noise: 0.9206013844926431
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.1287651785548087
    onset: 0.5
    duration: 1.9196057454258266
    rise: 0.4660063896068483
    off_axis_deg: 3.3571748020461545
    tremor: 0.0063573506260122415
  label: front
  faults: []
- name: cube-front-15
  object:
    shape: cube
    mass: 0.05605359069420873
    friction: 1.084235030900385
  sensor_noise: 1.6362156783398885
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.6408903867394402
    onset: 0.5
    duration: 1.8781647257324883
    rise: 0.44689309656786114
    off_axis_deg: 18.83462681757791
    tremor: 0.006012402331175748
  label: front
  faults: []
- name: cube-up-0
  object:
    shape: cube
    mass: 0.09810203810985885
    friction: 1.142156306560104
  sensor_noise: 1.0530275974494896
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.460536369198798
    onset: 0.5
    duration: 1.6869478843655887
    rise: 0.2565024990628967
    off_axis_deg: 5.738211832599493
    tremor: 0.047538626166866285
  label: up
  faults: []
- name: cube-up-1
  object:
    shape: cube
    mass: 0.39949943257423354
    friction: 1.073060428099668
  sensor_noise: 1.1102828780714975
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.6461951155315044
    onset: 0.5
    duration: 1.9322763188789684
    rise: 0.5600459717623338
    off_axis_deg: 5.2041296376941055
    tremor: 0.02151562438747174
  label: up
  faults: []
- name: cube-up-2
  object:
    shape: cube
    mass: 0.15378449324986643
    friction: 1.3432021671225725
  sensor_noise: 1.5237813522581907
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.767882885197552
    onset: 0.5
    duration: 1.5258574207109756
    rise: 0.3243499027299972
    off_axis_deg: 5.8846755942999955
    tremor: 0.03262649631111516
  label: up
  faults: []
- name: cube-up-3
  object:
    shape: cube
    mass: 0.2238131464373172
    friction: 0.7289783687801967
  sensor_noise: 1.5744384122930635
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.276351881034849
    onset: 0.5
    duration: 1.7410720468194074
    rise: 0.6307961204391921
    off_axis_deg: 19.671916759207456
    tremor: 0.050529349257224285
  label: up
  faults: []
- name: cube-up-4
  object:
    shape: cube
    mass: 0.0829007810127198
    friction: 0.6439445961174034
  sensor_noise: 1.0559646854229425
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.5541839976495178
    onset: 0.5
    duration: 1.705508841396729
    rise: 0.5390274885736623
    off_axis_deg: 19.914206766901643
    tremor: 0.054296157013098416
  label: up
  faults: []
- name: cube-up-5
  object:
    shape: cube
    mass: 0.34320895708929666
    friction: 0.7780325543116832
  sensor_noise: 0.6974443900953995
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.965526493778016
    onset: 0.5
    duration: 1.8466561985773198
    rise: 0.5399118045769341
    off_axis_deg: 19.878300150115123
    tremor: 0.03721108475806847
  label: up
  faults: []
- name: cube-up-6
  object:
    shape: cube
    mass: 0.0838641866854899
    friction: 1.2484106908089507
  sensor_noise: 0.5630775491903024
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.3282275660595335
    onset: 0.5
    duration: 1.7994400624722395
    rise: 0.3184280638564766
    off_axis_deg: 3.8315057587703616
    tremor: 0.021379309277767718
  label: up
  faults: []
- name: cube-up-7
  object:
    shape: cube
    mass: 0.47265406347271177
    friction: 1.073213643842918
  sensor_noise: 1.7844027724498814
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.4381319947078355
    onset: 0.5
    duration: 1.9576359873236513
    rise: 0.710034587223143
    off_axis_deg: 16.846036542053962
    tremor: 0.05320613677450679
  label: up
  faults: []
- name: cube-up-8
  object:
    shape: cube
    mass: 0.33436317292541196
    friction: 0.923774618176437
  sensor_noise: 1.0934966769622805
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.4437052482467019
    onset: 0.5
    duration: 1.9155716990609204
    rise: 0.5847449712202326
    off_axis_deg: 10.924364943304674
    tremor: 0.006641903744519802
  label: up
  faults: []
- name: cube-up-9
  object:
    shape: cube
    mass: 0.2724272534673155
    friction: 0.9060510225900374
  sensor_noise: 0.7452657737158408
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.1207482909733164
    onset: 0.5
    duration: 2.063500480275201
    rise: 0.5735945136496069
    off_axis_deg: 3.3146019476407806
    tremor: 0.04558338831545518
  label: up
  faults: []
- name: cube-up-10
  object:
    shape: cube
    mass: 0.08999881615033517
    friction: 1.4382969118017783
  sensor_noise: 1.5833204641668908
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.466320588860045
    onset: 0.5
    duration: 2.045581860059554
    rise: 0.6687746970083713
    off_axis_deg: 1.1921594515984801
    tremor: 0.019943591696893918
  label: up
  faults: []
- name: cube-up-11
  object:
    shape: cube
    mass: 0.11064326741848776
    friction: 0.7646557623126545
  sensor_noise: 1.0818046677977537
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.6909997926839213
    onset: 0.5
    duration: 1.5967114095761845
    rise: 0.2528071465673035
    off_axis_deg: 7.601641847293694
    tremor: 0.05359554430346898
  label: up
  faults: []
- name: cube-up-12
  object:
    shape: cube
    mass: 0.18834913118050806
    friction: 1.047933454885699
  sensor_noise: 0.6759786380218132
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.5433406489050068
    onset: 0.5
    duration: 1.9171801597351799
    rise: 0.7858613624270996
    off_axis_deg: 3.1030439661521303
    tremor: 0.009844547594121709
  label: up
  faults: []
- name: cube-up-13
  object:
    shape: cube
    mass: 0.3121259682873417
    friction: 1.4768137620646908
  sensor_noise: 0.9071336125737958
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.921578957861577
    onset: 0.5
    duration: 1.8429896689627934
    rise: 0.6695573630875545
    off_axis_deg: 0.7947747782241543
    tremor: 0.03013961737580768
  label: up
  faults: []
- name: cube-up-14
  object:
    shape: cube
    mass: 0.2679798163109438
    friction: 0.870673966915991
  sensor_noise: 1.0578893389116848
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.2245029127794185
    onset: 0.5
    duration: 1.7939755754777689
    rise: 0.5120628612630242
    off_axis_deg: 9.78974015754022
    tremor: 0.008017426566492025
  label: up
  faults: []
- name: cube-up-15
  object:
    shape: cube
    mass: 0.08338714308710882
    friction: 0.8023436361037128
  sensor_noise: 1.0814671542743064
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.163546679387409
    onset: 0.5
    duration: 1.929150919899729
    rise: 0.7741186702449181
    off_axis_deg: 14.839595320407923
    tremor: 0.04318446648786617
  label: up
  faults: []
- name: cube-down-0
  object:
    shape: cube
    mass: 0.23088174939513284
    friction: 0.6833921193430649
  sensor_noise: 1.8745111753650554
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.1713811516578407
    onset: 0.5
    duration: 1.711665608564295
    rise: 0.33450423461469314
    off_axis_deg: 8.923669994735217
    tremor: 0.05504826185140736
  label: down
  faults: []
- name: cube-down-1
  object:
    shape: cube
    mass: 0.08547054060464415
    friction: 1.31272119263042
  sensor_noise: 0.9309212879531018
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.4846359366943207
    onset: 0.5
    duration: 1.2162073515593146
    rise: 0.38324342978469983
    off_axis_deg: 5.823271544118159
    tremor: 0.009736370445197649
  label: down
  faults: []
- name: cube-down-2
  object:
    shape: cube
    mass: 0.24181464373270262
    friction: 0.8793420416606574
  sensor_noise: 1.0781110603056112
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.558769163820582
    onset: 0.5
    duration: 1.3648151931102959
    rise: 0.4959893101902547
    off_axis_deg: 16.258818282578254
    tremor: 0.01617756829598596
  label: down
  faults: []
- name: cube-down-3
  object:
    shape: cube
    mass: 0.20043598289371028
    friction: 1.1864835568838583
  sensor_noise: 1.9840292893883213
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.646593470246685
    onset: 0.5
    duration: 1.2203829917788434
    rise: 0.29551028406876273
    off_axis_deg: 11.623993129221343
    tremor: 0.039699158496118686
  label: down
  faults: []
- name: cube-down-4
  object:
    shape: cube
    mass: 0.16018316216747097
    friction: 0.9572760002262208
  sensor_noise: 0.5896396701908739
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.246634880606498
    onset: 0.5
    duration: 1.6667151477124653
    rise: 0.5002412347057064
    off_axis_deg: 8.195125168576281
    tremor: 0.026527169176167497
  label: down
  faults: []
- name: cube-down-5
  object:
    shape: cube
    mass: 0.1008587247538287
    friction: 0.9085065866362168
  sensor_noise: 0.9222098439330193
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.853422692797392
    onset: 0.5
    duration: 1.7859133368347329
    rise: 0.3382830164462818
    off_axis_deg: 0.8622121397087668
    tremor: 0.015880927651964107
  label: down
  faults: []
- name: cube-down-6
  object:
    shape: cube
    mass: 0.4873839234838118
    friction: 0.5014392961655162
  sensor_noise: 0.7436864868397697
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.452397867521047
    onset: 0.5
    duration: 1.7612256242898847
    rise: 0.7839595899044542
    off_axis_deg: 11.35905016179084
    tremor: 0.035234858809718377
  label: down
  faults: []
- name: cube-down-7
  object:
    shape: cube
    mass: 0.24832133376852927
    friction: 0.5272638066709998
  sensor_noise: 1.1165251523407962
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.2340067729709818
    onset: 0.5
    duration: 1.6552399881920032
    rise: 0.7661299986459191
    off_axis_deg: 19.89001819352669
    tremor: 0.07316047234287744
  label: down
  faults: []
- name: cube-down-8
  object:
    shape: cube
    mass: 0.36881191838470007
    friction: 1.0922852597650012
  sensor_noise: 1.181139788744812
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.877395780843897
    onset: 0.5
    duration: 1.9482968212146337
    rise: 0.45485324129605187
    off_axis_deg: 2.8640161164806166
    tremor: 0.06119381606494185
  label: down
  faults: []
- name: cube-down-9
  object:
    shape: cube
    mass: 0.3844910816772082
    friction: 0.7392502305398115
  sensor_noise: 1.1780860614026927
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.0059517338247979
    onset: 0.5
    duration: 2.0206779060336357
    rise: 0.7489352252218082
    off_axis_deg: 0.28062336105195484
    tremor: 0.06827650192693195
  label: down
  faults: []
- name: cube-down-10
  object:
    shape: cube
    mass: 0.3388444632327081
    friction: 0.5616542014423327
  sensor_noise: 0.5254515965353643
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.805311259349618
    onset: 0.5
    duration: 1.6679051959171336
    rise: 0.3260180633571792
    off_axis_deg: 3.9522071920101265
    tremor: 0.045341007861567195
  label: down
  faults: []
- name: cube-down-11
  object:
    shape: cube
    mass: 0.21756664532689757
    friction: 1.4238830003807257
  sensor_noise: 1.1260747282418513
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.7069893417236996
    onset: 0.5
    duration: 1.7553947990021692
    rise: 0.31372901394288366
    off_axis_deg: 3.583929925183531
    tremor: 0.058503810285121305
  label: down
  faults: []
- name: cube-down-12
  object:
    shape: cube
    mass: 0.14630562271888833
    friction: 1.1400714174119573
  sensor_noise: 1.8443348443081504
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.232613794018219
    onset: 0.5
    duration: 2.1014327678675837
    rise: 0.64258303702816
    off_axis_deg: 17.571231737992246
    tremor: 0.06534077685996556
  label: down
  faults: []
- name: cube-down-13
  object:
    shape: cube
    mass: 0.4807942384512379
    friction: 0.9765490466395326
  sensor_noise: 1.9459147091110887
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.3623758074718615
    onset: 0.5
    duration: 1.1983660280624904
    rise: 0.27626120091921497
    off_axis_deg: 9.75479739162624
    tremor: 0.004257305907072908
  label: down
  faults: []
- name: cube-down-14
  object:
    shape: cube
    mass: 0.41364769331005985
    friction: 0.8025487754665218
  sensor_noise: 1.4531644605566103
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.290601037497735
    onset: 0.5
    duration: 1.3343537153588172
    rise: 0.5055072934731764
    off_axis_deg: 13.69513912177288
    tremor: 0.058457245230043926
  label: down
  faults: []
- name: cube-down-15
  object:
    shape: cube
    mass: 0.11691993810477497
    friction: 1.1459728557910238
  sensor_noise: 1.008902192612777
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.9402565819963775
    onset: 0.5
    duration: 1.214377411306205
    rise: 0.39112576776638275
    off_axis_deg: 8.43664157751693
    tremor: 0.01570086438081959
  label: down
  faults: []
- name: cube-joint_grasp-0
  object:
    shape: cube
    mass: 0.37206409577940164
    friction: 1.070163700028169
  sensor_noise: 0.8276780331780309
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1655032471488071
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0431077658094072
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-1
  object:
    shape: cube
    mass: 0.1946251289760706
    friction: 1.3588672857497879
  sensor_noise: 0.772498832577864
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3902511364077573
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.020353654459269493
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-2
  object:
    shape: cube
    mass: 0.0861330891772453
    friction: 1.346147320714739
  sensor_noise: 1.6939169069952087
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.30795435272976013
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07210425342633597
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-3
  object:
    shape: cube
    mass: 0.3714105916501659
    friction: 1.4218462340656113
  sensor_noise: 1.3595127775288312
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3089425760728569
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06694274789264487
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-4
  object:
    shape: cube
    mass: 0.3530978103564996
    friction: 0.5836075350416968
  sensor_noise: 1.3301212398478413
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.13392361733752614
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07149932872317223
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-5
  object:
    shape: cube
    mass: 0.12143476334554879
    friction: 0.6522140275270925
  sensor_noise: 0.7544370689539783
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3240240918523759
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.020570279409012616
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-6
  object:
    shape: cube
    mass: 0.0652109799899137
    friction: 1.3129166949308342
  sensor_noise: 1.8047486083565678
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4293668702301797
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.036178862806738904
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-7
  object:
    shape: cube
    mass: 0.09152731647233542
    friction: 1.2014676267100266
  sensor_noise: 1.0309136642576007
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.35774489965663214
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05179812767603263
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-8
  object:
    shape: cube
    mass: 0.08480798488131606
    friction: 1.1423557366930082
  sensor_noise: 1.1929620564638952
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2682535622837983
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0277253603314714
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-9
  object:
    shape: cube
    mass: 0.26944237894723094
    friction: 1.3992633719855725
  sensor_noise: 1.834924218115404
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3431670088357561
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06842898044476255
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-10
  object:
    shape: cube
    mass: 0.28330480319175627
    friction: 0.6213231168045474
  sensor_noise: 1.561040187807356
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3043611373002072
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09608106094833287
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-11
  object:
    shape: cube
    mass: 0.3767658270887782
    friction: 0.513385332277026
  sensor_noise: 1.3692774517634592
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.15356549111044648
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.02920516073268327
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-12
  object:
    shape: cube
    mass: 0.15600608317567033
    friction: 0.5669980330773882
  sensor_noise: 1.1423237392934495
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.29326680975352337
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06610690325222016
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-13
  object:
    shape: cube
    mass: 0.2465576979735402
    friction: 0.6733035894946132
  sensor_noise: 1.3152986225992538
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.16779908327903825
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07901047277225354
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-14
  object:
    shape: cube
    mass: 0.15644250569661228
    friction: 1.105941767937426
  sensor_noise: 0.7670096584542663
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1271980494022311
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.025753157717828074
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-15
  object:
    shape: cube
    mass: 0.4529133833533606
    friction: 1.1840989036379415
  sensor_noise: 1.1277704189422264
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.424180504110213
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09467915080911436
  label: joint_grasp
  faults: []
- name: cube-twist-0
  object:
    shape: cube
    mass: 0.3107095921344653
    friction: 0.7069834754390231
  sensor_noise: 1.7452790641413096
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.036216384649431416
    onset: 0.5
    duration: 1.4877398380943863
    rise: 0.4926456481962367
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-1
  object:
    shape: cube
    mass: 0.1618022695538172
    friction: 0.6649322296351843
  sensor_noise: 0.5207622946354467
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.02185702959307942
    onset: 0.5
    duration: 1.3836909498299756
    rise: 0.26546869600324735
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-2
  object:
    shape: cube
    mass: 0.21583565154676765
    friction: 1.4803817608813281
  sensor_noise: 1.3651300077007158
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.0366071808259738
    onset: 0.5
    duration: 1.261792872207645
    rise: 0.5148124805592442
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-3
  object:
    shape: cube
    mass: 0.05541629482249308
    friction: 1.3456100578202688
  sensor_noise: 1.8854400084008962
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.014045237146860599
    onset: 0.5
    duration: 0.9363674706873694
    rise: 0.24365717977544074
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-4
  object:
    shape: cube
    mass: 0.2638486969066755
    friction: 0.6741280046127377
  sensor_noise: 1.5878361040862972
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.031318769697856456
    onset: 0.5
    duration: 1.4752861871705596
    rise: 0.4077718099494829
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-5
  object:
    shape: cube
    mass: 0.28682039772249757
    friction: 1.4048766775294657
  sensor_noise: 0.654230412826206
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.03860899730490429
    onset: 0.5
    duration: 1.4809639666491967
    rise: 0.5232114120140254
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-6
  object:
    shape: cube
    mass: 0.3725779656171423
    friction: 1.0712840345409367
  sensor_noise: 1.9905467003711539
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.027803719607740557
    onset: 0.5
    duration: 1.6902167471564493
    rise: 0.5250718778327712
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-7
  object:
    shape: cube
    mass: 0.19118171866679823
    friction: 0.792716701148111
  sensor_noise: 1.0305469417389903
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.010868765817459821
    onset: 0.5
    duration: 1.4162830203856784
    rise: 0.3429425581329092
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-8
  object:
    shape: cube
    mass: 0.354751545140089
    friction: 1.3348352393071263
  sensor_noise: 0.6772361298564908
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.03107237597455488
    onset: 0.5
    duration: 1.657022410755764
    rise: 0.511707835170826
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-9
  object:
    shape: cube
    mass: 0.2964501170905591
    friction: 1.4699023272216727
  sensor_noise: 1.7342335408139147
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.037720641616791624
    onset: 0.5
    duration: 1.4874547568689231
    rise: 0.3180085603491484
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-10
  object:
    shape: cube
    mass: 0.25604684315102755
    friction: 0.616986230276
  sensor_noise: 1.315300717228725
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.03954186150811188
    onset: 0.5
    duration: 1.5859003476090596
    rise: 0.4873266867780493
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-11
  object:
    shape: cube
    mass: 0.18318370047065752
    friction: 1.044860098701491
  sensor_noise: 1.141656832495437
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.018059766998636227
    onset: 0.5
    duration: 0.9532242953393638
    rise: 0.30501634324046356
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-12
  object:
    shape: cube
    mass: 0.4004296201989423
    friction: 1.0676247508480259
  sensor_noise: 0.9156941282054566
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.026167218072132396
    onset: 0.5
    duration: 1.2544553810326082
    rise: 0.27073155332778376
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-13
  object:
    shape: cube
    mass: 0.13295639327121
    friction: 1.3133019440971208
  sensor_noise: 1.940851646012137
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.024264147513844807
    onset: 0.5
    duration: 1.5977084466383067
    rise: 0.5104733523280885
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-14
  object:
    shape: cube
    mass: 0.4877861124023311
    friction: 1.325587002805166
  sensor_noise: 0.7298445622587202
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.025902599234203287
    onset: 0.5
    duration: 1.5032791045988447
    rise: 0.5552506762934137
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-15
  object:
    shape: cube
    mass: 0.46769806156863725
    friction: 0.5666516192324988
  sensor_noise: 1.4349826100370535
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.02749828795343355
    onset: 0.5
    duration: 1.110412664773048
    rise: 0.28532423945038754
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-bump-0
  object:
    shape: cube
    mass: 0.3343291175595632
    friction: 1.214269852989076
  sensor_noise: 0.6208223708735008
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 6.602730111597149
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-1
  object:
    shape: cube
    mass: 0.37405897728126064
    friction: 1.1661304642400712
  sensor_noise: 0.5160517142808634
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 8.390073063317704
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-2
  object:
    shape: cube
    mass: 0.38521035764396755
    friction: 0.8623487278363376
  sensor_noise: 1.1505057297724095
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 5.338299349286123
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-3
  object:
    shape: cube
    mass: 0.2612626771126405
    friction: 0.5056819001402167
  sensor_noise: 1.7363480996425473
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 7.191942925790551
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-4
  object:
    shape: cube
    mass: 0.20862105868216846
    friction: 1.0374406492862882
  sensor_noise: 1.9248355378492183
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 3.8545590570281982
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-5
  object:
    shape: cube
    mass: 0.38000668655409303
    friction: 0.7668460847868666
  sensor_noise: 1.328528304324268
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 4.003382522680297
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-6
  object:
    shape: cube
    mass: 0.4884499707266145
    friction: 0.5219448031537457
  sensor_noise: 1.8864103445137914
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 6.429665537742234
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-7
  object:
    shape: cube
    mass: 0.38549842647783117
    friction: 1.2044492664242044
  sensor_noise: 1.991748218831746
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 6.295379359738758
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-8
  object:
    shape: cube
    mass: 0.46505356417867677
    friction: 1.0675476155911974
  sensor_noise: 0.5362674799449156
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 8.927490891386473
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-9
  object:
    shape: cube
    mass: 0.4579190103623663
    friction: 1.28243077396078
  sensor_noise: 0.9974552325970361
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 9.392298595951539
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-10
  object:
    shape: cube
    mass: 0.31963961517183576
    friction: 0.6423274437649974
  sensor_noise: 0.6757089275752324
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 9.620932896283596
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-11
  object:
    shape: cube
    mass: 0.053592516628670345
    friction: 1.2821680179760482
  sensor_noise: 1.8952692380096685
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 9.19788666508399
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-12
  object:
    shape: cube
    mass: 0.3257439412575136
    friction: 1.0402829983157797
  sensor_noise: 0.628626470845208
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 3.6349181647015962
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-13
  object:
    shape: cube
    mass: 0.347347968518533
    friction: 1.3411479311857928
  sensor_noise: 1.2913592491135977
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 6.525745677377637
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-14
  object:
    shape: cube
    mass: 0.247706414635409
    friction: 1.1797090146895453
  sensor_noise: 1.3292788006627143
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 5.368101425516884
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-15
  object:
    shape: cube
    mass: 0.08909166947867295
    friction: 1.4288542304960277
  sensor_noise: 0.9041050994372326
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 4.033398430905117
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-insist-0
  object:
    shape: cube
    mass: 0.340240673280321
    friction: 0.5747909310933907
  sensor_noise: 1.076769871036281
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.032062158003708
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.47313414665547837
    tremor: 0.06122016136564949
    rate: 6.943920518107912
  label: back
  faults: []
- name: cube-insist-1
  object:
    shape: cube
    mass: 0.41213730520373776
    friction: 1.1758556145186754
  sensor_noise: 1.2896933572726381
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.9360049417916905
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 4.242161544063359
    tremor: 0.0725175265687102
    rate: 4.244942955368611
  label: back
  faults: []
- name: cube-insist-2
  object:
    shape: cube
    mass: 0.2768176461175973
    friction: 1.1359518756890272
  sensor_noise: 1.9693551502001332
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.857364362646981
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.6462524968823802
    tremor: 0.062161911334029665
    rate: 3.451007422707659
  label: back
  faults: []
- name: cube-insist-3
  object:
    shape: cube
    mass: 0.08084626891118436
    friction: 1.1528077334406106
  sensor_noise: 0.818827865899773
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.656545867054824
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 5.233261248646892
    tremor: 0.018614512306756936
    rate: 9.61084968882224
  label: back
  faults: []
- name: cube-insist-4
  object:
    shape: cube
    mass: 0.3389030893951577
    friction: 0.5453686617522727
  sensor_noise: 1.8014441635046126
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.170064127438773
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 2.1721470675340404
    tremor: 0.02668031361274089
    rate: 7.348032645304326
  label: back
  faults: []
- name: cube-insist-5
  object:
    shape: cube
    mass: 0.34271233089615394
    friction: 1.351019214447469
  sensor_noise: 0.607513288213744
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.800833422510818
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 11.595198926773193
    tremor: 0.04245404334667323
    rate: 8.95269574744339
  label: back
  faults: []
- name: cube-insist-6
  object:
    shape: cube
    mass: 0.20844538985642508
    friction: 0.6157144896262168
  sensor_noise: 1.4743952421109427
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.6275546048391885
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 5.946388814469456
    tremor: 0.05683193351049013
    rate: 8.437976004656866
  label: back
  faults: []
- name: cube-insist-7
  object:
    shape: cube
    mass: 0.057414126044257
    friction: 0.5982255068624082
  sensor_noise: 1.702832504523357
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.346509452245565
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 12.148193865522291
    tremor: 0.06740525672245608
    rate: 8.161992093601626
  label: back
  faults: []
- name: cube-insist-8
  object:
    shape: cube
    mass: 0.0571006798568771
    friction: 0.8121663268359987
  sensor_noise: 1.0565885185466886
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.4873979730283295
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 17.164817014075773
    tremor: 0.06599673600215321
    rate: 2.2863249765334546
  label: back
  faults: []
- name: cube-insist-9
  object:
    shape: cube
    mass: 0.21924329245329982
    friction: 0.7493158753455537
  sensor_noise: 1.462658282898503
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.230793067513075
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 12.170709378331972
    tremor: 0.0049339318792549405
    rate: 7.174389877741324
  label: back
  faults: []
- name: cube-insist-10
  object:
    shape: cube
    mass: 0.1560377786806991
    friction: 1.2336459478055017
  sensor_noise: 1.8212711331483538
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.9079612424992085
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 11.760217739645544
    tremor: 0.05500733034028235
    rate: 8.159145308901703
  label: back
  faults: []
- name: cube-insist-11
  object:
    shape: cube
    mass: 0.2939694957222923
    friction: 1.300744185029144
  sensor_noise: 1.8291035103225437
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.4780240267924185
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.04896409032637106
    tremor: 0.04433941486639165
    rate: 2.9715451510765067
  label: back
  faults: []
- name: cube-insist-12
  object:
    shape: cube
    mass: 0.48928562652052787
    friction: 1.3022581328453873
  sensor_noise: 0.8980147257052463
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.679846083361378
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 1.2872988582955913
    tremor: 0.01838035715911438
    rate: 9.715247212914651
  label: back
  faults: []
- name: cube-insist-13
  object:
    shape: cube
    mass: 0.3739992730701433
    friction: 0.9254368301024136
  sensor_noise: 1.738731016549105
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.7846107552923165
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.06751395105125457
    tremor: 0.04068428086980255
    rate: 8.804153244576405
  label: back
  faults: []
- name: cube-insist-14
  object:
    shape: cube
    mass: 0.41679490257444296
    friction: 1.2497709288275274
  sensor_noise: 1.0904882469184631
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.8508598729262165
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 3.819843840874848
    tremor: 0.07023660582968765
    rate: 5.498416944516305
  label: back
  faults: []
- name: cube-insist-15
  object:
    shape: cube
    mass: 0.30287342313001114
    friction: 0.5445139088941469
  sensor_noise: 1.5604052347392294
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.82342125380357
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 2.3475337163786514
    tremor: 0.07571666409987732
    rate: 3.960982250069458
  label: back
  faults: []
- name: cube-approach-0
  object:
    shape: cube
    mass: 0.29190244857249065
    friction: 1.2252260909730945
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.762981888644432
    displacement:
    - -0.1450459074382613
    - -0.07875310224477368
    - 0.16487539253929792
    turn_deg:
    - -7.172650456713545
    - 1.9510125404283696
    - 11.48701743409778
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.1525127341685995
    onset: 1.5629728757681967
    duration: 1.6419116107776273
    rise: 0.3158041782500574
    off_axis_deg: 13.148123594546544
    tremor: 0.0685541734013958
  label: approach
  faults: []
- name: cube-approach-1
  object:
    shape: cube
    mass: 0.11488650475049103
    friction: 1.111403408038787
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9012451915160742
    displacement:
    - -0.03800253149274246
    - -0.03270065962863768
    - -0.2764246150261449
    turn_deg:
    - 6.028790004040156
    - 5.818543825463218
    - 76.5723408911596
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.377163463133949
    onset: 1.8826163571584846
    duration: 1.7199981713702264
    rise: 0.5027581281720617
    off_axis_deg: 18.15491863511663
    tremor: 0.021882606323704482
  label: approach
  faults: []
- name: cube-approach-2
  object:
    shape: cube
    mass: 0.27761807588863324
    friction: 1.3045245036991935
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7052756656729667
    displacement:
    - 0.21483870273614267
    - 0.1332873263439705
    - 0.11155071050221772
    turn_deg:
    - 8.323653819619626
    - 0.26190631527045605
    - -18.32669391991257
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.13581568959145
    onset: 1.2326438613613728
    duration: 1.6227955553131053
    rise: 0.7698270367806985
    off_axis_deg: 10.463104109831558
    tremor: 0.0029468247642853917
  label: approach
  faults: []
- name: cube-approach-3
  object:
    shape: cube
    mass: 0.4176065685607153
    friction: 1.4089482712322028
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8798811380628561
    displacement:
    - -0.4005230190201708
    - 0.33348302263243584
    - 0.07800538742033389
    turn_deg:
    - 2.704647073264005
    - -28.751375448880673
    - -52.057246650218076
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.1550566322241482
    onset: 1.9137992534677983
    duration: 1.7095066053081465
    rise: 0.5038995118468395
    off_axis_deg: 19.645987928723425
    tremor: 0.02569402839988163
  label: approach
  faults: []
- name: cube-approach-4
  object:
    shape: cube
    mass: 0.3339374511036539
    friction: 1.1673275766656728
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2757733123175194
    displacement:
    - 0.19516027599847902
    - 0.3374612523761873
    - 0.3248620324521933
    turn_deg:
    - 5.448576209847218
    - -11.701379609315408
    - 73.62399834787658
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.615732918659452
    onset: 2.7018876607710283
    duration: 1.9459139031560186
    rise: 0.5871628973586476
    off_axis_deg: 9.28390693648986
    tremor: 0.06155891536972848
  label: approach
  faults: []
- name: cube-approach-5
  object:
    shape: cube
    mass: 0.15862875441339197
    friction: 0.9400938766853356
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1158305227515102
    displacement:
    - -0.23106087666043465
    - -0.28805057672036943
    - -0.15950357164364765
    turn_deg:
    - -3.7627894607521664
    - -26.764670222563307
    - -10.202189694049778
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.8756443001588754
    onset: 1.88260890393402
    duration: 1.479234074191848
    rise: 0.3939338410869364
    off_axis_deg: 3.6528580728721116
    tremor: 0.03244823752696065
  label: approach
  faults: []
- name: cube-approach-6
  object:
    shape: cube
    mass: 0.08351505349007236
    friction: 0.697200936692927
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.959095924370131
    displacement:
    - -0.13303550522056645
    - 0.29436408641509126
    - -0.1655952018007693
    turn_deg:
    - -10.836017873351139
    - -11.042458383949205
    - 48.77352782089619
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.774879507785165
    onset: 1.789797093307286
    duration: 1.5578791562017347
    rise: 0.2487041595016062
    off_axis_deg: 13.299605459440876
    tremor: 0.05262528211359424
  label: approach
  faults: []
- name: cube-approach-7
  object:
    shape: cube
    mass: 0.27951350836449335
    friction: 0.9400307112204729
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.794095709562697
    displacement:
    - 0.232435811215682
    - 0.20792381289319276
    - 0.022223044823912512
    turn_deg:
    - -15.794627912965675
    - -14.162931451453932
    - 61.6087671027839
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.0091632173442426
    onset: 1.9137480273972225
    duration: 1.2431151479370597
    rise: 0.2725162466565015
    off_axis_deg: 3.0808069346493383
    tremor: 0.006388722697457858
  label: approach
  faults: []
- name: cube-approach-8
  object:
    shape: cube
    mass: 0.3834543640987367
    friction: 0.9442453167254039
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2034349037521581
    displacement:
    - 0.20254093229732695
    - -0.31492381585564494
    - 0.2719939974836607
    turn_deg:
    - 2.1108826591626704
    - 6.461985321629461
    - 30.062223622373935
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.7450065448246495
    onset: 2.2944404098831037
    duration: 1.4866327046158312
    rise: 0.22624976339664868
    off_axis_deg: 12.743378299646963
    tremor: 0.04920405435766034
  label: approach
  faults: []
- name: cube-approach-9
  object:
    shape: cube
    mass: 0.3204737358821844
    friction: 0.6717050856249766
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.042812117013486
    displacement:
    - -0.06403578555946655
    - -0.39996775016589364
    - -0.27527168638237687
    turn_deg:
    - 0.49913106403324137
    - -4.996113243225823
    - 50.72882108236266
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.554167848811958
    onset: 2.5057868932777767
    duration: 1.73943745892107
    rise: 0.4626850904081727
    off_axis_deg: 5.607400727656692
    tremor: 0.048836431676456196
  label: approach
  faults: []
- name: cube-approach-10
  object:
    shape: cube
    mass: 0.2698914590002241
    friction: 1.2089213718538043
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7244701951746081
    displacement:
    - 0.19689725760414387
    - 0.016886061160375068
    - -0.13316963112023897
    turn_deg:
    - 7.636189789317051
    - 19.322295964171268
    - 67.87052228678311
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.2793538499029191
    duration: 1.695915533050187
    rise: 0.6299262904771155
    off_axis_deg: 7.706954139894597
    tremor: 0.009625665544247335
  label: approach
  faults: []
- name: cube-approach-11
  object:
    shape: cube
    mass: 0.15350785126612843
    friction: 1.029053557325761
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.057576791244932
    displacement:
    - -0.044756808455167385
    - -0.2891259075985781
    - -0.49793171508826306
    turn_deg:
    - -10.305227484892097
    - 12.868882408489197
    - 86.1523737245997
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.398846313304909
    onset: 1.7716113812072307
    duration: 1.3124979048728518
    rise: 0.32529658679649043
    off_axis_deg: 3.588119825670699
    tremor: 0.03258716247271967
  label: approach
  faults: []
- name: cube-approach-12
  object:
    shape: cube
    mass: 0.43826922949054037
    friction: 1.0901953327607614
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7680087651363865
    displacement:
    - -0.006298308088033643
    - 0.22289621809574509
    - 0.15826121521034134
    turn_deg:
    - -5.025803094793045
    - 17.006271833035537
    - -68.27744337842196
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.239246566718962
    duration: 1.8818573909949328
    rise: 0.6264334875552555
    off_axis_deg: 16.721146485489623
    tremor: 0.051080281707484236
  label: approach
  faults: []
- name: cube-approach-13
  object:
    shape: cube
    mass: 0.16568466561991896
    friction: 1.18914749875356
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.6888146718308602
    displacement:
    - 0.13149656745832705
    - 0.13559571630188785
    - 0.1227140619756741
    turn_deg:
    - -5.293979454638386
    - -6.287920901332991
    - 77.01765436679585
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.936724893120737
    onset: 1.4943481486829404
    duration: 1.465591457235849
    rise: 0.27065021102486153
    off_axis_deg: 3.550853045789495
    tremor: 0.003978821833413066
  label: approach
  faults: []
- name: cube-approach-14
  object:
    shape: cube
    mass: 0.3020617164713146
    friction: 0.8443146404219812
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0552899514213252
    displacement:
    - -0.16789006254050623
    - -0.09061489687661199
    - 0.37183087275310633
    turn_deg:
    - 3.1083271151481595
    - -24.849073354869038
    - 72.02030696732734
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.383629084695247
    onset: 2.095152944905661
    duration: 2.063575358268583
    rise: 0.6749112123485854
    off_axis_deg: 4.102157526991594
    tremor: 0.06365656271719149
  label: approach
  faults: []
- name: cube-approach-15
  object:
    shape: cube
    mass: 0.08369418402672013
    friction: 0.9361599274649166
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2059976693199062
    displacement:
    - 0.13623931275462972
    - 0.25354188594733207
    - 0.42410238608493056
    turn_deg:
    - 1.4347809840993027
    - 0.00463594346059832
    - -6.576689417979367
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.83624189420271
    onset: 2.3817961451411866
    duration: 2.160019105871938
    rise: 0.6704979218039175
    off_axis_deg: 16.419510060811934
    tremor: 0.03063185569544789
  label: approach
  faults: []
- name: cube-sequence-front-up
  object:
    shape: cube
    mass: 0.49959055817315634
    friction: 0.9563894364855419
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.9066807331020637
    onset: 0.5
    duration: 1.6053310683319122
    rise: 0.4308389612185232
    off_axis_deg: 18.235428386104758
    tremor: 0.03994783390821647
  - kind: pull
    direction: up
    magnitude: 1.1857184708164756
    onset: 2.905331068331912
    duration: 1.4007144074128877
    rise: 0.5552361461069466
    off_axis_deg: 18.763012536779836
    tremor: 0.00455121448630516
  - kind: pull
    direction: back
    magnitude: 4.746590114329207
    onset: 5.106045475744799
    duration: 1.6826382834568085
    rise: 0.2524190554084849
    off_axis_deg: 15.494219720193403
    tremor: 0.05004815087244773
  label: sequence
  faults: []
- name: cube-sequence-front-down
  object:
    shape: cube
    mass: 0.10655202217006096
    friction: 0.650180581031965
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.35578166812049
    onset: 0.5
    duration: 1.422361131400451
    rise: 0.3538884999047765
    off_axis_deg: 3.3407433369431816
    tremor: 0.03435459414392738
  - kind: pull
    direction: down
    magnitude: 1.4126297254123061
    onset: 2.7223611314004508
    duration: 1.9394321947144286
    rise: 0.7757491197516941
    off_axis_deg: 12.608282810657164
    tremor: 0.050573088780843954
  - kind: pull
    direction: back
    magnitude: 3.9861676257276417
    onset: 5.461793326114879
    duration: 1.2409837091393876
    rise: 0.2389381492270511
    off_axis_deg: 5.980364874838542
    tremor: 0.02004597745868037
  label: sequence
  faults: []
- name: cube-sequence-front-twist
  object:
    shape: cube
    mass: 0.29138477351313946
    friction: 1.20337078268587
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.864667681055268
    onset: 0.5
    duration: 1.3484409241027817
    rise: 0.39196600062037756
    off_axis_deg: 11.566740110469354
    tremor: 0.003938569792988487
  - kind: torque
    axis: yaw
    magnitude: 0.011206335815970112
    onset: 2.6484409241027818
    duration: 0.9574900089645201
    rise: 0.2999320068738718
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.0652169643532625
    onset: 4.405930933067302
    duration: 1.5784481920491786
    rise: 0.5115486373317246
    off_axis_deg: 4.553008952243154
    tremor: 0.05843738193486494
  label: sequence
  faults: []
- name: cube-sequence-front-bump
  object:
    shape: cube
    mass: 0.24819823727919604
    friction: 1.305417689237924
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.244064664586915
    onset: 0.5
    duration: 1.4439098142527342
    rise: 0.6021800606226406
    off_axis_deg: 0.1508258075328972
    tremor: 0.07653074184414285
  - kind: impulse
    direction: down
    magnitude: 6.001023231727342
    onset: 2.743909814252734
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.492564440033207
    onset: 3.5639098142527343
    duration: 1.6390382315840033
    rise: 0.39183358534422263
    off_axis_deg: 4.9621275689552675
    tremor: 0.024542998542193165
  label: sequence
  faults: []
- name: cube-sequence-up-front
  object:
    shape: cube
    mass: 0.24474825634728453
    friction: 0.5088206749080134
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.586416886088625
    onset: 0.5
    duration: 1.1791639177378235
    rise: 0.25815441141776074
    off_axis_deg: 0.9436306058043664
    tremor: 0.04997138513278962
  - kind: pull
    direction: front
    magnitude: 3.2227511898281667
    onset: 2.4791639177378233
    duration: 1.4408863212652423
    rise: 0.2695241590956963
    off_axis_deg: 4.2971575834447755
    tremor: 0.036919542167972205
  - kind: pull
    direction: back
    magnitude: 3.7714557407501066
    onset: 4.720050239003066
    duration: 1.6337799455446695
    rise: 0.45568726991529124
    off_axis_deg: 17.81266652104929
    tremor: 0.06018452060971681
  label: sequence
  faults: []
- name: cube-sequence-up-down
  object:
    shape: cube
    mass: 0.3817596897998932
    friction: 1.0445488296420686
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.321090729852392
    onset: 0.5
    duration: 1.3221002778041937
    rise: 0.28997220839659665
    off_axis_deg: 9.536593092378777
    tremor: 0.051921339732311306
  - kind: pull
    direction: down
    magnitude: 4.5109598544089815
    onset: 2.6221002778041935
    duration: 1.839200656158455
    rise: 0.5269380821417978
    off_axis_deg: 11.51208480468381
    tremor: 0.03549135294855449
  - kind: pull
    direction: back
    magnitude: 2.54030662445504
    onset: 5.261300933962649
    duration: 1.354936798746912
    rise: 0.49914040768263296
    off_axis_deg: 8.36958547883399
    tremor: 0.0024240732605709694
  label: sequence
  faults: []
- name: cube-sequence-up-twist
  object:
    shape: cube
    mass: 0.05090331858156655
    friction: 1.2080840211374735
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.0615265366442563
    onset: 0.5
    duration: 1.6039491547654057
    rise: 0.7522389591994789
    off_axis_deg: 7.212597693372946
    tremor: 0.0729693282104339
  - kind: torque
    axis: pitch
    magnitude: 0.016495676490430874
    onset: 2.9039491547654057
    duration: 0.9514686254944853
    rise: 0.2628695251479232
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.655417780259891
    duration: 1.5735938779117162
    rise: 0.2868457243832856
    off_axis_deg: 18.761041005727645
    tremor: 0.07346219421944747
  label: sequence
  faults: []
- name: cube-sequence-up-bump
  object:
    shape: cube
    mass: 0.36064205793639714
    friction: 1.0762493442905243
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.001661624671073
    onset: 0.5
    duration: 1.8546797948175746
    rise: 0.4524453602031467
    off_axis_deg: 11.901170288570196
    tremor: 0.06654023671714283
  - kind: impulse
    direction: front
    magnitude: 3.6345708348708645
    onset: 3.154679794817574
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.0085908738065745
    onset: 3.9746797948175745
    duration: 1.6681803008274494
    rise: 0.4332584628199632
    off_axis_deg: 6.138170511893721
    tremor: 0.06540630784707362
  label: sequence
  faults: []
- name: cube-sequence-down-front
  object:
    shape: cube
    mass: 0.23336463169942268
    friction: 1.451097685134073
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.9930741955412077
    onset: 0.5
    duration: 1.3584232268377443
    rise: 0.22841717149081253
    off_axis_deg: 11.887325835776325
    tremor: 0.056049526161410075
  - kind: pull
    direction: front
    magnitude: 3.893139358379534
    onset: 2.658423226837744
    duration: 1.425081952881479
    rise: 0.20588610695884046
    off_axis_deg: 1.9636097975050548
    tremor: 0.0016189155090242302
  - kind: pull
    direction: back
    magnitude: 2.2002800668130176
    onset: 4.883505179719223
    duration: 1.2768803435641463
    rise: 0.23472896226035464
    off_axis_deg: 6.62699596478409
    tremor: 0.06786460453898827
  label: sequence
  faults: []
- name: cube-sequence-down-up
  object:
    shape: cube
    mass: 0.3684026974596846
    friction: 1.1756375061665787
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.8517840330014415
    onset: 0.5
    duration: 1.7996414118669815
    rise: 0.7252249851668291
    off_axis_deg: 7.17500544405369
    tremor: 0.046418920755794194
  - kind: pull
    direction: up
    magnitude: 1.7988336596605188
    onset: 3.0996414118669815
    duration: 1.6871183817153472
    rise: 0.2782221975821393
    off_axis_deg: 19.025385283143784
    tremor: 0.007872853544016963
  - kind: pull
    direction: back
    magnitude: 4.526222459382838
    onset: 5.5867597935823285
    duration: 1.3250469648300705
    rise: 0.3115538785598365
    off_axis_deg: 0.28608945637437655
    tremor: 0.06932900651948729
  label: sequence
  faults: []
- name: cube-sequence-down-twist
  object:
    shape: cube
    mass: 0.38017863366442983
    friction: 0.7402019267838807
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.6467960629682064
    onset: 0.5
    duration: 1.1548883439118205
    rise: 0.22954097759974845
    off_axis_deg: 15.111016975211014
    tremor: 0.06943585895275659
  - kind: torque
    axis: roll
    magnitude: 0.031336121691159007
    onset: 2.4548883439118203
    duration: 1.5827363333065954
    rise: 0.5746494595541055
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.8376246772184155
    duration: 1.248877347383489
    rise: 0.4134666603758912
    off_axis_deg: 9.21868660492266
    tremor: 0.0034952740951180506
  label: sequence
  faults: []
- name: cube-sequence-down-bump
  object:
    shape: cube
    mass: 0.41463372064563025
    friction: 1.4060873235649891
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.39259752702003
    onset: 0.5
    duration: 2.1561392688312173
    rise: 0.680708754484231
    off_axis_deg: 2.900291955781875
    tremor: 0.004438466778735046
  - kind: impulse
    direction: up
    magnitude: 6.796533422305799
    onset: 3.456139268831217
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.896197192466569
    onset: 4.276139268831217
    duration: 1.4609081242988948
    rise: 0.36389411683850753
    off_axis_deg: 5.696386338835618
    tremor: 0.00659686702541845
  label: sequence
  faults: []
- name: cube-sequence-twist-front
  object:
    shape: cube
    mass: 0.13578466256987942
    friction: 1.2666593988311845
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.033210883540136855
    onset: 0.5
    duration: 1.3764389607621221
    rise: 0.5692622233115316
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 3.6781539040596254
    onset: 2.6764389607621224
    duration: 1.447040373741282
    rise: 0.566357420096087
    off_axis_deg: 11.045791295936132
    tremor: 0.07464454779096749
  - kind: pull
    direction: back
    magnitude: 2.0779745204089872
    onset: 4.923479334503404
    duration: 2.0156625751000288
    rise: 0.7929977144416667
    off_axis_deg: 2.254175955653561
    tremor: 0.0385783968307358
  label: sequence
  faults: []
- name: cube-sequence-twist-up
  object:
    shape: cube
    mass: 0.2018878994634128
    friction: 1.179442546919127
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.028780323979197435
    onset: 0.5
    duration: 1.6129785166492963
    rise: 0.45648550189936504
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 1.8789058972915313
    onset: 2.9129785166492965
    duration: 2.0475373649072033
    rise: 0.6194659918622056
    off_axis_deg: 14.534621837847679
    tremor: 0.05895748698035539
  - kind: pull
    direction: back
    magnitude: 4.844280511023532
    onset: 5.7605158815565
    duration: 1.567167088187688
    rise: 0.21141127492754788
    off_axis_deg: 1.2786197609912064
    tremor: 0.04543026940098667
  label: sequence
  faults: []
- name: cube-sequence-twist-down
  object:
    shape: cube
    mass: 0.21976415502882202
    friction: 0.7510096781475375
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.033478807230206846
    onset: 0.5
    duration: 0.9894394859817388
    rise: 0.3791702445228943
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 2.2593811779364397
    onset: 2.289439485981739
    duration: 1.8043620313571558
    rise: 0.456564326683369
    off_axis_deg: 11.938257875558447
    tremor: 0.023088620479776455
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.893801517338894
    duration: 1.2868990653429189
    rise: 0.4851605446026277
    off_axis_deg: 3.01390548861719
    tremor: 0.022440274284947704
  label: sequence
  faults: []
- name: cube-sequence-twist-bump
  object:
    shape: cube
    mass: 0.2120898147106734
    friction: 1.1278131972774836
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.01711268573372693
    onset: 0.5
    duration: 1.218230981853555
    rise: 0.41051737150355017
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: impulse
    direction: front
    magnitude: 8.047590177159483
    onset: 2.518230981853555
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.5309356149268
    onset: 3.338230981853555
    duration: 1.801885184021029
    rise: 0.699165450175423
    off_axis_deg: 0.6767220722032041
    tremor: 0.009642372565100744
  label: sequence
  faults: []
- name: cube-sequence-bump-front
  object:
    shape: cube
    mass: 0.0951583821059688
    friction: 0.5463677688101104
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 6.366725603255363
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 3.988294701251981
    onset: 1.32
    duration: 1.9506100282447285
    rise: 0.7817272943452016
    off_axis_deg: 5.661827908762554
    tremor: 0.011774226363428363
  - kind: pull
    direction: back
    magnitude: 4.3594713765395205
    onset: 4.070610028244729
    duration: 1.5627957169593376
    rise: 0.6285331364178868
    off_axis_deg: 13.444181156719836
    tremor: 0.0006454831050509924
  label: sequence
  faults: []
- name: cube-sequence-bump-up
  object:
    shape: cube
    mass: 0.47031731326685977
    friction: 1.2932882547292577
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 5.237279264369269
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 1.3765085570779556
    onset: 1.32
    duration: 1.9053736667445904
    rise: 0.7524626769376226
    off_axis_deg: 14.514865275821219
    tremor: 0.07728251644372723
  - kind: pull
    direction: back
    magnitude: 2.2330126050160835
    onset: 4.02537366674459
    duration: 1.8041135830188073
    rise: 0.36786163209473277
    off_axis_deg: 18.00977415657487
    tremor: 0.0005005619427762653
  label: sequence
  faults: []
- name: cube-sequence-bump-down
  object:
    shape: cube
    mass: 0.2091054216103484
    friction: 0.7519216628911889
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 4.746244035210223
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 4.271372707262845
    onset: 1.32
    duration: 2.057328482738023
    rise: 0.6937270884667149
    off_axis_deg: 16.280804730369272
    tremor: 0.034874592260694934
  - kind: pull
    direction: back
    magnitude: 4.3050107362534265
    onset: 4.177328482738023
    duration: 1.738975149591416
    rise: 0.5026206531432007
    off_axis_deg: 4.719764760328198
    tremor: 0.05056573918246455
  label: sequence
  faults: []
- name: cube-sequence-bump-twist
  object:
    shape: cube
    mass: 0.14499036949501587
    friction: 0.9651048820848837
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 8.172423446322282
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: torque
    axis: -yaw
    magnitude: 0.029805617496212737
    onset: 1.32
    duration: 1.307031041601766
    rise: 0.3921414630389616
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.556681719656263
    onset: 3.427031041601766
    duration: 1.5799035694806696
    rise: 0.7144281189963797
    off_axis_deg: 13.280923144401036
    tremor: 0.07284079511516744
  label: sequence
  faults: []
- name: cylinder-back-0
  object:
    shape: cylinder
    mass: 0.18909955996006222
    friction: 0.6066301064491044
  sensor_noise: 0.5350601704437421
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.5194820663271535
    onset: 0.5
    duration: 1.3592014735814826
    rise: 0.20484267030312503
    off_axis_deg: 1.1643720818475578
    tremor: 0.0031031436048266237
  label: back
  faults: []
- name: cylinder-back-1
  object:
    shape: cylinder
    mass: 0.44566612546128426
    friction: 0.7085733454597984
  sensor_noise: 1.1300062526293304
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.582562715978933
    onset: 0.5
    duration: 1.7231655359495095
    rise: 0.30900444268573224
    off_axis_deg: 7.337112388935825
    tremor: 0.05241753516616592
  label: back
  faults: []
- name: cylinder-back-2
  object:
    shape: cylinder
    mass: 0.09421143275858743
    friction: 1.4392991379745101
  sensor_noise: 0.5644617349616945
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.82258713752382
    onset: 0.5
    duration: 1.413660163335409
    rise: 0.3964431846515811
    off_axis_deg: 10.062322460286815
    tremor: 0.005582694964430459
  label: back
  faults: []
- name: cylinder-back-3
  object:
    shape: cylinder
    mass: 0.4668518218556745
    friction: 0.7884175192037981
  sensor_noise: 1.0927097100763314
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.8554419291838067
    onset: 0.5
    duration: 1.4413619368816524
    rise: 0.32246704207446486
    off_axis_deg: 11.600965922616584
    tremor: 0.03585158644420895
  label: back
  faults: []
- name: cylinder-back-4
  object:
    shape: cylinder
    mass: 0.07242473346149186
    friction: 1.4464583426831528
  sensor_noise: 1.538631346907645
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.785572968421678
    onset: 0.5
    duration: 1.9204060586270075
    rise: 0.7574859919499617
    off_axis_deg: 13.083989128099848
    tremor: 0.06687838474388669
  label: back
  faults: []
- name: cylinder-back-5
  object:
    shape: cylinder
    mass: 0.29261757130737714
    friction: 1.2969519479857008
  sensor_noise: 1.2874026031659884
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.7963773314990314
    onset: 0.5
    duration: 1.2475099828547045
    rise: 0.23511329694691635
    off_axis_deg: 17.485290269545857
    tremor: 0.0171223632268703
  label: back
  faults: []
- name: cylinder-back-6
  object:
    shape: cylinder
    mass: 0.3893076681679814
    friction: 1.1974674304534452
  sensor_noise: 1.3093283830870965
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.0854076257816456
    onset: 0.5
    duration: 1.746528034733148
    rise: 0.58888736817359
    off_axis_deg: 9.898412924096942
    tremor: 0.02872018310296319
  label: back
  faults: []
- name: cylinder-back-7
  object:
    shape: cylinder
    mass: 0.33528923063428306
    friction: 0.5886172550614232
  sensor_noise: 1.5024876559601883
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.1800489167955925
    onset: 0.5
    duration: 1.6243479429923593
    rise: 0.628955497522693
    off_axis_deg: 16.55111562180678
    tremor: 0.04377764870693655
  label: back
  faults: []
- name: cylinder-back-8
  object:
    shape: cylinder
    mass: 0.0968109143204656
    friction: 1.4230503707515287
  sensor_noise: 0.89226881997797
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.3698117725803387
    onset: 0.5
    duration: 1.6179722583937752
    rise: 0.6647070196711373
    off_axis_deg: 8.695853479833335
    tremor: 0.07938685244375956
  label: back
  faults: []
- name: cylinder-back-9
  object:
    shape: cylinder
    mass: 0.47983645051386487
    friction: 0.8461355469293613
  sensor_noise: 1.9822404652431476
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.449322535427807
    onset: 0.5
    duration: 1.2730191737651957
    rise: 0.40644683067070336
    off_axis_deg: 1.261345360110251
    tremor: 0.05896373477701694
  label: back
  faults: []
- name: cylinder-back-10
  object:
    shape: cylinder
    mass: 0.41538766542859795
    friction: 0.5976978390689404
  sensor_noise: 1.4863591101412488
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.104624476525242
    onset: 0.5
    duration: 1.771845530941173
    rise: 0.5977685804902471
    off_axis_deg: 17.360035541707692
    tremor: 0.033623538067611126
  label: back
  faults: []
- name: cylinder-back-11
  object:
    shape: cylinder
    mass: 0.24026809598899257
    friction: 0.5468704883327724
  sensor_noise: 0.5000463292551458
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.9747289202207345
    onset: 0.5
    duration: 1.713597916212223
    rise: 0.3391637866385532
    off_axis_deg: 8.134562470661331
    tremor: 0.06340547020887789
  label: back
  faults: []
- name: cylinder-back-12
  object:
    shape: cylinder
    mass: 0.3712982389165631
    friction: 1.21524394468557
  sensor_noise: 1.5671959104050683
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.118561229162149
    onset: 0.5
    duration: 1.3764884760604514
    rise: 0.4757958312879847
    off_axis_deg: 5.46940470454095
    tremor: 0.06559173946079819
  label: back
  faults: []
- name: cylinder-back-13
  object:
    shape: cylinder
    mass: 0.24534124731795803
    friction: 1.2016570573478864
  sensor_noise: 0.7150833289858548
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.3350183849449082
    onset: 0.5
    duration: 1.6347157528910516
    rise: 0.4572744210553755
    off_axis_deg: 6.209210552772191
    tremor: 0.04916290009254183
  label: back
  faults: []
- name: cylinder-back-14
  object:
    shape: cylinder
    mass: 0.4912753880688831
    friction: 1.105820806723394
  sensor_noise: 1.9832296730808212
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.9584490242862818
    onset: 0.5
    duration: 1.9156183611470299
    rise: 0.5944295599924065
    off_axis_deg: 18.236530310929055
    tremor: 0.007664424157017819
  label: back
  faults: []
- name: cylinder-back-15
  object:
    shape: cylinder
    mass: 0.2584651007817191
    friction: 1.369958639442235
  sensor_noise: 1.8939500678855477
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.6636413883776333
    onset: 0.5
    duration: 2.054221493817646
    rise: 0.5731871406045216
    off_axis_deg: 7.841605307488102
    tremor: 0.0029535531714538353
  label: back
  faults: []
- name: cylinder-front-0
  object:
    shape: cylinder
    mass: 0.40444439887015116
    friction: 0.9274708256159507
  sensor_noise: 0.7217614492967837
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.6128617158028544
    onset: 0.5
    duration: 1.39885838302466
    rise: 0.48947053815928676
    off_axis_deg: 12.380617284847705
    tremor: 0.060899608586610754
  label: front
  faults: []
- name: cylinder-front-1
  object:
    shape: cylinder
    mass: 0.19912996557105578
    friction: 0.8154744461139087
  sensor_noise: 1.8813743431490244
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.4260380759540383
    onset: 0.5
    duration: 1.379735100483554
    rise: 0.40800698566448157
    off_axis_deg: 19.953799420036468
    tremor: 0.011968453143715294
  label: front
  faults: []
- name: cylinder-front-2
  object:
    shape: cylinder
    mass: 0.46869421589511995
    friction: 1.3294189478205063
  sensor_noise: 1.8159053715761566
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.768387217254855
    onset: 0.5
    duration: 1.966575409867951
    rise: 0.5584340284343294
    off_axis_deg: 17.599425736905193
    tremor: 0.010977058946186658
  label: front
  faults: []
- name: cylinder-front-3
  object:
    shape: cylinder
    mass: 0.06969650508572293
    friction: 0.5371975884589395
  sensor_noise: 0.5950453350416672
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.6453254860065436
    onset: 0.5
    duration: 2.009508647804321
    rise: 0.6056645783188701
    off_axis_deg: 15.75651806269751
    tremor: 0.0005556924002584651
  label: front
  faults: []
- name: cylinder-front-4
  object:
    shape: cylinder
    mass: 0.46364420818987423
    friction: 1.0132712252612897
  sensor_noise: 1.8633010572400412
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.4870782395613737
    onset: 0.5
    duration: 2.1806273063252553
    rise: 0.6808960003318862
    off_axis_deg: 19.630648140287647
    tremor: 0.02122528029797782
  label: front
  faults: []
- name: cylinder-front-5
  object:
    shape: cylinder
    mass: 0.40209010808585455
    friction: 1.3545208910680195
  sensor_noise: 1.0187089365258635
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.5261153617286256
    onset: 0.5
    duration: 1.7657115431027601
    rise: 0.4068745750396471
    off_axis_deg: 3.474484923414176
    tremor: 0.003179431439647109
  label: front
  faults: []
- name: cylinder-front-6
  object:
    shape: cylinder
    mass: 0.4315015100745469
    friction: 1.042849912131567
  sensor_noise: 0.8052240581505652
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.467158357667223
    onset: 0.5
    duration: 1.4168035065620348
    rise: 0.2134079043703908
    off_axis_deg: 15.331005847690687
    tremor: 0.010469427851208746
  label: front
  faults: []
- name: cylinder-front-7
  object:
    shape: cylinder
    mass: 0.27297165410288543
    friction: 1.3982903127911168
  sensor_noise: 1.2762230691849425
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.27507063242026
    onset: 0.5
    duration: 1.4292633087705822
    rise: 0.2050103012692075
    off_axis_deg: 18.781920677817187
    tremor: 0.07178399030525033
  label: front
  faults: []
- name: cylinder-front-8
  object:
    shape: cylinder
    mass: 0.37592355830130864
    friction: 0.8135184581974744
  sensor_noise: 1.2884959945982808
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.5547689725062233
    onset: 0.5
    duration: 1.8287459035426492
    rise: 0.571795067824244
    off_axis_deg: 19.668722338015336
    tremor: 0.03435062089436194
  label: front
  faults: []
- name: cylinder-front-9
  object:
    shape: cylinder
    mass: 0.27094065364881925
    friction: 1.2731649471329858
  sensor_noise: 0.5445512794647556
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.7280659968560137
    onset: 0.5
    duration: 2.031333694698273
    rise: 0.7522374615500134
    off_axis_deg: 15.667805654701546
    tremor: 0.07523564432775776
  label: front
  faults: []
- name: cylinder-front-10
  object:
    shape: cylinder
    mass: 0.34300293134236426
    friction: 0.9230107289225782
  sensor_noise: 1.0785512743979264
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.853059614026502
    onset: 0.5
    duration: 1.8383497639938353
    rise: 0.5010275905555819
    off_axis_deg: 8.80968343393414
    tremor: 0.0493488305284725
  label: front
  faults: []
- name: cylinder-front-11
  object:
    shape: cylinder
    mass: 0.17827531028511157
    friction: 1.1157759248350465
  sensor_noise: 1.3618543711650386
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.488891394573087
    onset: 0.5
    duration: 1.6997808532802918
    rise: 0.5664095083338276
    off_axis_deg: 2.1918961512615875
    tremor: 0.020743538240701572
  label: front
  faults: []
- name: cylinder-front-12
  object:
    shape: cylinder
    mass: 0.17831159513933592
    friction: 0.6473358122053126
  sensor_noise: 1.7211725235072743
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.5787768579056545
    onset: 0.5
    duration: 1.97858088698769
    rise: 0.5654153171087061
    off_axis_deg: 17.527717052833246
    tremor: 0.0688278055253351
  label: front
  faults: []
- name: cylinder-front-13
  object:
    shape: cylinder
    mass: 0.05112042246880828
    friction: 1.4719432975253999
  sensor_noise: 1.2516090874025614
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.153146706216592
    onset: 0.5
    duration: 1.71723055771607
    rise: 0.4590253664633478
    off_axis_deg: 19.83504467089652
    tremor: 0.07153363224289551
  label: front
  faults: []
- name: cylinder-front-14
  object:
    shape: cylinder
    mass: 0.48694620583076936
    friction: 0.9740673690583053
  sensor_noise: 1.0996922983694037
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.56311101298997
    onset: 0.5
    duration: 1.4363754675005336
    rise: 0.6269165991135082
    off_axis_deg: 11.994733022824098
    tremor: 0.01752956100102268
  label: front
  faults: []
- name: cylinder-front-15
  object:
    shape: cylinder
    mass: 0.06482481722025651
    friction: 1.2155491439426584
  sensor_noise: 1.629638982531015
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.539578135307268
    onset: 0.5
    duration: 1.1947187412217515
    rise: 0.30008118054769484
    off_axis_deg: 19.735089561728515
    tremor: 0.07287282036465383
  label: front
  faults: []
- name: cylinder-up-0
  object:
    shape: cylinder
    mass: 0.13532578469321138
    friction: 0.6963656500990665
  sensor_noise: 1.7651697056264952
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.7821434311878956
    onset: 0.5
    duration: 1.9520607742544227
    rise: 0.5484377482217478
    off_axis_deg: 9.298954012321072
    tremor: 0.003106894313852546
  label: up
  faults: []
- name: cylinder-up-1
  object:
    shape: cylinder
    mass: 0.37715561210818316
    friction: 1.1662564299804496
  sensor_noise: 1.9328309855865495
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.660312350268812
    onset: 0.5
    duration: 1.059942115499645
    rise: 0.21901365698494613
    off_axis_deg: 1.0085331740706915
    tremor: 0.03706003541104724
  label: up
  faults: []
- name: cylinder-up-2
  object:
    shape: cylinder
    mass: 0.34426174485346545
    friction: 1.1247428088082705
  sensor_noise: 1.5310644364074837
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.6722377926178549
    onset: 0.5
    duration: 1.1735294448464728
    rise: 0.2615641242255451
    off_axis_deg: 8.197574125798289
    tremor: 0.044230067840889994
  label: up
  faults: []
- name: cylinder-up-3
  object:
    shape: cylinder
    mass: 0.2868114173950535
    friction: 0.6133909353631654
  sensor_noise: 1.8783542346041222
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.042782610720111
    onset: 0.5
    duration: 1.675215397126986
    rise: 0.4830304692153934
    off_axis_deg: 3.0588095070284416
    tremor: 0.03385825305280781
  label: up
  faults: []
- name: cylinder-up-4
  object:
    shape: cylinder
    mass: 0.3817685427511933
    friction: 0.9013104515575863
  sensor_noise: 1.0584844934126294
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.287317775751117
    onset: 0.5
    duration: 1.5354247382919444
    rise: 0.3857171185357263
    off_axis_deg: 15.696392851286934
    tremor: 0.04886354116238461
  label: up
  faults: []
- name: cylinder-up-5
  object:
    shape: cylinder
    mass: 0.3476322139852611
    friction: 0.6111375785607507
  sensor_noise: 1.8645479921419628
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.832808456216986
    onset: 0.5
    duration: 1.7536655167189874
    rise: 0.5109060986456659
    off_axis_deg: 16.93276590848138
    tremor: 0.03404273642616298
  label: up
  faults: []
- name: cylinder-up-6
  object:
    shape: cylinder
    mass: 0.4656102804252404
    friction: 1.29753031580498
  sensor_noise: 0.5764185838102649
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.4355458203437244
    onset: 0.5
    duration: 1.5466265741211827
    rise: 0.7253535963219795
    off_axis_deg: 15.68434216002321
    tremor: 0.05508385407056033
  label: up
  faults: []
- name: cylinder-up-7
  object:
    shape: cylinder
    mass: 0.1990055122140545
    friction: 1.0184353924045788
  sensor_noise: 1.5205898767728092
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.760564914812468
    onset: 0.5
    duration: 1.974258101914884
    rise: 0.5437302384011743
    off_axis_deg: 8.304037913296042
    tremor: 0.013608592356513008
  label: up
  faults: []
- name: cylinder-up-8
  object:
    shape: cylinder
    mass: 0.42072128413985554
    friction: 0.7544722479236667
  sensor_noise: 1.3947063158111197
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.9793058594617947
    onset: 0.5
    duration: 1.1822707556025502
    rise: 0.2195660368762315
    off_axis_deg: 18.070945270205925
    tremor: 0.06139803379388122
  label: up
  faults: []
- name: cylinder-up-9
  object:
    shape: cylinder
    mass: 0.08657747300767224
    friction: 0.5642375027190938
  sensor_noise: 1.529331715633611
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.7631819782697145
    onset: 0.5
    duration: 1.3102781423789174
    rise: 0.3928005003094239
    off_axis_deg: 3.4114568231955755
    tremor: 0.029316576795628144
  label: up
  faults: []
- name: cylinder-up-10
  object:
    shape: cylinder
    mass: 0.34740056084927523
    friction: 0.8626394666833778
  sensor_noise: 0.8359412706452811
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.1366142204845286
    onset: 0.5
    duration: 1.8897851723835848
    rise: 0.45253340386551466
    off_axis_deg: 12.965192747233722
    tremor: 0.019721328947520062
  label: up
  faults: []
- name: cylinder-up-11
  object:
    shape: cylinder
    mass: 0.4370232042711735
    friction: 0.5599751653116352
  sensor_noise: 1.2610879687748042
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.227710243160205
    onset: 0.5
    duration: 1.640517531740727
    rise: 0.2675707223681133
    off_axis_deg: 8.43702771794436
    tremor: 0.0018290083078542807
  label: up
  faults: []
- name: cylinder-up-12
  object:
    shape: cylinder
    mass: 0.3540693902118919
    friction: 1.1298433632787028
  sensor_noise: 1.8169563378634896
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.7084050194154923
    onset: 0.5
    duration: 1.8786794413756562
    rise: 0.46581714337214675
    off_axis_deg: 2.9059658129871058
    tremor: 0.0646271940593193
  label: up
  faults: []
- name: cylinder-up-13
  object:
    shape: cylinder
    mass: 0.2888645872141688
    friction: 1.2743612852277346
  sensor_noise: 1.682540247083837
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.9071188285880956
    onset: 0.5
    duration: 1.281245983183153
    rise: 0.4612993936892535
    off_axis_deg: 9.165183745041217
    tremor: 0.01598479095521216
  label: up
  faults: []
- name: cylinder-up-14
  object:
    shape: cylinder
    mass: 0.23345610766166414
    friction: 1.4259439430434084
  sensor_noise: 1.7943611480333184
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.260554190903117
    onset: 0.5
    duration: 1.7520246340949592
    rise: 0.5143156098791694
    off_axis_deg: 19.008338318467622
    tremor: 0.07670835525383989
  label: up
  faults: []
- name: cylinder-up-15
  object:
    shape: cylinder
    mass: 0.2023890663089959
    friction: 1.2864514684613941
  sensor_noise: 1.0537746942898218
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.5993195314944066
    onset: 0.5
    duration: 1.4758167489981808
    rise: 0.46252205496603904
    off_axis_deg: 2.9615920505034454
    tremor: 0.053046238411645776
  label: up
  faults: []
- name: cylinder-down-0
  object:
    shape: cylinder
    mass: 0.30121587274057005
    friction: 0.8263569531998118
  sensor_noise: 1.1063231116711318
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.0400278404964354
    onset: 0.5
    duration: 1.565265303169653
    rise: 0.20290199723847444
    off_axis_deg: 16.03517020053411
    tremor: 0.0706963009132605
  label: down
  faults: []
- name: cylinder-down-1
  object:
    shape: cylinder
    mass: 0.43941181194331275
    friction: 1.3319737892870183
  sensor_noise: 0.5070669817673829
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.428903912057345
    onset: 0.5
    duration: 1.4044716846345042
    rise: 0.5930829733663947
    off_axis_deg: 0.49615536769785473
    tremor: 0.06593683329099326
  label: down
  faults: []
- name: cylinder-down-2
  object:
    shape: cylinder
    mass: 0.062916189875186
    friction: 0.6098039318356376
  sensor_noise: 1.1799194497706815
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.346253526618124
    onset: 0.5
    duration: 1.7958587421590653
    rise: 0.45372677050401145
    off_axis_deg: 10.790604530504632
    tremor: 0.04659324102098011
  label: down
  faults: []
- name: cylinder-down-3
  object:
    shape: cylinder
    mass: 0.49920378938511717
    friction: 1.3510725198443518
  sensor_noise: 1.6685465283745349
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.658226321380757
    onset: 0.5
    duration: 1.6440054558413097
    rise: 0.41647461539057584
    off_axis_deg: 19.755676508900702
    tremor: 0.05989229707865909
  label: down
  faults: []
- name: cylinder-down-4
  object:
    shape: cylinder
    mass: 0.27899347339611985
    friction: 1.0648929737008441
  sensor_noise: 0.8146599987167287
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.3289275856287723
    onset: 0.5
    duration: 1.3917877862675165
    rise: 0.2485672020876753
    off_axis_deg: 6.4339824604959865
    tremor: 0.022188607364320375
  label: down
  faults: []
- name: cylinder-down-5
  object:
    shape: cylinder
    mass: 0.07833301315856696
    friction: 1.064981782915738
  sensor_noise: 0.5487859741547424
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.9130287003933573
    onset: 0.5
    duration: 1.7546527376336583
    rise: 0.3294232933330875
    off_axis_deg: 13.65081428092659
    tremor: 0.02031224350604675
  label: down
  faults: []
- name: cylinder-down-6
  object:
    shape: cylinder
    mass: 0.33229458167795717
    friction: 0.5785457710290178
  sensor_noise: 1.9532546329316347
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.2421698014418907
    onset: 0.5
    duration: 1.2803341496394247
    rise: 0.3676684091706981
    off_axis_deg: 15.35124432291116
    tremor: 0.04797514345772529
  label: down
  faults: []
- name: cylinder-down-7
  object:
    shape: cylinder
    mass: 0.1973670886659748
    friction: 0.6376940849586618
  sensor_noise: 1.3290005890247156
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.0718818728492074
    onset: 0.5
    duration: 1.347803170671983
    rise: 0.35960359225099703
    off_axis_deg: 8.539178028384612
    tremor: 0.02722683757347525
  label: down
  faults: []
- name: cylinder-down-8
  object:
    shape: cylinder
    mass: 0.4853990410572954
    friction: 1.4326917147897147
  sensor_noise: 1.5636019818344833
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.9761325927597135
    onset: 0.5
    duration: 1.6932700433786834
    rise: 0.7630329806535783
    off_axis_deg: 7.60601377814343
    tremor: 0.04885393785693481
  label: down
  faults: []
- name: cylinder-down-9
  object:
    shape: cylinder
    mass: 0.4140748623201918
    friction: 1.497460513716128
  sensor_noise: 0.6103505818649317
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.089166120546773
    onset: 0.5
    duration: 1.695712270569988
    rise: 0.42435341886492034
    off_axis_deg: 11.745752122519985
    tremor: 0.029101192156911395
  label: down
  faults: []
- name: cylinder-down-10
  object:
    shape: cylinder
    mass: 0.47789004847148553
    friction: 1.0455186998456751
  sensor_noise: 1.2022937690083788
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.723345644605526
    onset: 0.5
    duration: 1.2175993596518158
    rise: 0.3303543177123597
    off_axis_deg: 14.334326198533825
    tremor: 0.015699972449186656
  label: down
  faults: []
- name: cylinder-down-11
  object:
    shape: cylinder
    mass: 0.2574218334772774
    friction: 1.331626117022566
  sensor_noise: 1.5460652592867983
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.7692626948000783
    onset: 0.5
    duration: 1.9683763840633508
    rise: 0.6995142104670966
    off_axis_deg: 13.562735555450685
    tremor: 0.03554471336123991
  label: down
  faults: []
- name: cylinder-down-12
  object:
    shape: cylinder
    mass: 0.48708845290576075
    friction: 0.9983023820305778
  sensor_noise: 1.7937135112807738
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.2122172200330006
    onset: 0.5
    duration: 1.4870803262057528
    rise: 0.39172855848356974
    off_axis_deg: 5.564278098544133
    tremor: 0.06199445673047626
  label: down
  faults: []
- name: cylinder-down-13
  object:
    shape: cylinder
    mass: 0.16518936370481918
    friction: 1.1465624209279062
  sensor_noise: 1.6150520651484885
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.337256974332152
    onset: 0.5
    duration: 1.5452144655354147
    rise: 0.6495775188654827
    off_axis_deg: 7.2744052337047
    tremor: 0.06177168099013938
  label: down
  faults: []
- name: cylinder-down-14
  object:
    shape: cylinder
    mass: 0.29528661449849924
    friction: 1.0314089865903036
  sensor_noise: 1.2671708028600535
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.021368190222457
    onset: 0.5
    duration: 1.9580330907532177
    rise: 0.7500398573102207
    off_axis_deg: 3.968178901405015
    tremor: 0.035114929980151637
  label: down
  faults: []
- name: cylinder-down-15
  object:
    shape: cylinder
    mass: 0.2611086217491981
    friction: 0.6437832662919684
  sensor_noise: 1.0213630034590189
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.3654666417602424
    onset: 0.5
    duration: 1.3319673733352895
    rise: 0.2577741799229557
    off_axis_deg: 1.3673503580016844
    tremor: 0.0597610825205963
  label: down
  faults: []
- name: cylinder-joint_grasp-0
  object:
    shape: cylinder
    mass: 0.23718023381101672
    friction: 0.9019621130561183
  sensor_noise: 1.6887901154431955
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.11922910935616159
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07326096707242095
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-1
  object:
    shape: cylinder
    mass: 0.24014262511677748
    friction: 0.5863242293334154
  sensor_noise: 0.6303556277087405
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.15693912204623184
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07729036304124742
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-2
  object:
    shape: cylinder
    mass: 0.08102975148559964
    friction: 0.5241117343132963
  sensor_noise: 1.3564162948493212
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.22650808857524907
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06170883251819126
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-3
  object:
    shape: cylinder
    mass: 0.19067168037579596
    friction: 0.7878081059608837
  sensor_noise: 0.5009255164109423
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.224621256284218
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09331773185732413
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-4
  object:
    shape: cylinder
    mass: 0.1921249213589421
    friction: 0.7121679406932488
  sensor_noise: 1.217903907811516
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.13851158797611332
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03850105339668474
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-5
  object:
    shape: cylinder
    mass: 0.11758188011871336
    friction: 0.8139677150537444
  sensor_noise: 1.740454233634992
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.38537826710066647
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0441490995754631
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-6
  object:
    shape: cylinder
    mass: 0.3086974780892585
    friction: 0.5550984299406639
  sensor_noise: 1.736182433510952
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.22570226147080388
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.02829946771626716
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-7
  object:
    shape: cylinder
    mass: 0.3575023158467138
    friction: 1.323344736928684
  sensor_noise: 0.9030491646523651
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.15060705331854432
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.030892616157995132
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-8
  object:
    shape: cylinder
    mass: 0.28819483674461643
    friction: 0.9597237664188798
  sensor_noise: 1.7653726697865533
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.47474887640430785
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05679947620102649
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-9
  object:
    shape: cylinder
    mass: 0.29235881709474887
    friction: 0.9252475182315795
  sensor_noise: 0.8661861150441044
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2429331941289594
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07220473814477582
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-10
  object:
    shape: cylinder
    mass: 0.21609306553691665
    friction: 1.4328657858806686
  sensor_noise: 0.9998742747156941
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.42014697075042984
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.029194288414002793
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-11
  object:
    shape: cylinder
    mass: 0.2224164017102916
    friction: 1.1444456081972807
  sensor_noise: 1.011727732586364
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3425038605818034
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.044174862685037355
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-12
  object:
    shape: cylinder
    mass: 0.13869186220771124
    friction: 1.1124558866519119
  sensor_noise: 1.6299728858788705
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.10016558191632502
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09007270493704041
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-13
  object:
    shape: cylinder
    mass: 0.061445610283706514
    friction: 1.463306996223713
  sensor_noise: 0.8613382861908057
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4596729740215947
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0883572016304377
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-14
  object:
    shape: cylinder
    mass: 0.2601641957107812
    friction: 0.7918313049420481
  sensor_noise: 0.9637685826181714
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.20660605911258753
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09546070775209627
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-15
  object:
    shape: cylinder
    mass: 0.3110554194462699
    friction: 1.2411450462691718
  sensor_noise: 1.4262671736862222
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.15139823007107434
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0985505818816425
  label: joint_grasp
  faults: []
- name: cylinder-twist-0
  object:
    shape: cylinder
    mass: 0.3786571166901497
    friction: 1.3187960811163588
  sensor_noise: 1.4741728700606045
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.034621232811735854
    onset: 0.5
    duration: 1.5364256831069967
    rise: 0.41563519891279654
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-1
  object:
    shape: cylinder
    mass: 0.2902022707313198
    friction: 0.998155242940673
  sensor_noise: 1.4428020591318145
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.016477272673042147
    onset: 0.5
    duration: 1.471248246533886
    rise: 0.5069134904933617
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-2
  object:
    shape: cylinder
    mass: 0.14971734669443976
    friction: 1.1318107286176666
  sensor_noise: 1.7257259537452692
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.020313209293121214
    onset: 0.5
    duration: 1.4433445767459623
    rise: 0.578197056137699
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-3
  object:
    shape: cylinder
    mass: 0.3510100599149
    friction: 0.7963189713064199
  sensor_noise: 1.9543447678021122
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.02511659360030435
    onset: 0.5
    duration: 1.2648090441796476
    rise: 0.4047007319376854
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-4
  object:
    shape: cylinder
    mass: 0.2949336774114477
    friction: 0.9440308716874982
  sensor_noise: 0.6543390799384845
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.016241373015825525
    onset: 0.5
    duration: 1.4895659063618543
    rise: 0.4133527692283913
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-5
  object:
    shape: cylinder
    mass: 0.42526379786818563
    friction: 0.6143428816379269
  sensor_noise: 1.2421433358936136
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.012656467983771938
    onset: 0.5
    duration: 1.2588758606317305
    rise: 0.4616177316909551
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-6
  object:
    shape: cylinder
    mass: 0.05879631625678483
    friction: 1.346176288159096
  sensor_noise: 0.9965852839054793
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.032905649516714916
    onset: 0.5
    duration: 1.5796629983562283
    rise: 0.5770134338793794
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-7
  object:
    shape: cylinder
    mass: 0.15438705700936928
    friction: 1.3860957217763326
  sensor_noise: 0.9802946797162405
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.01632673762861327
    onset: 0.5
    duration: 1.0128198087162161
    rise: 0.21464478730039663
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-8
  object:
    shape: cylinder
    mass: 0.27215829924472257
    friction: 1.2504533779052691
  sensor_noise: 1.6430833527543043
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.0260877666527495
    onset: 0.5
    duration: 0.9943536957339902
    rise: 0.31752954604477346
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-9
  object:
    shape: cylinder
    mass: 0.41509009810912545
    friction: 1.1493728862670771
  sensor_noise: 0.5451040692238189
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.0130630086932402
    onset: 0.5
    duration: 1.0239786781291502
    rise: 0.34176120372487884
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-10
  object:
    shape: cylinder
    mass: 0.3162656033206832
    friction: 0.8557702885083459
  sensor_noise: 0.8276063977823584
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.018545317207687456
    onset: 0.5
    duration: 1.127854233985636
    rise: 0.25522752547942684
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-11
  object:
    shape: cylinder
    mass: 0.25681894753085277
    friction: 1.424171563264669
  sensor_noise: 1.9256151432225674
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.011722477945282904
    onset: 0.5
    duration: 1.1702901144611735
    rise: 0.56769817843917
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-12
  object:
    shape: cylinder
    mass: 0.3433130156609765
    friction: 1.498885933178241
  sensor_noise: 1.0070930111113476
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.026326205380390037
    onset: 0.5
    duration: 1.3993684167337381
    rise: 0.2617574122810194
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-13
  object:
    shape: cylinder
    mass: 0.29743017668667604
    friction: 1.0941905578896556
  sensor_noise: 1.0591722744305083
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.013664214337368138
    onset: 0.5
    duration: 1.0091464501134637
    rise: 0.4087935331622967
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-14
  object:
    shape: cylinder
    mass: 0.1397968984760558
    friction: 1.14470938730185
  sensor_noise: 1.956536566987162
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.01918673900128149
    onset: 0.5
    duration: 1.371152353270275
    rise: 0.3465455649200855
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-15
  object:
    shape: cylinder
    mass: 0.3426067934318515
    friction: 0.907452809735513
  sensor_noise: 1.070604113310264
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.01341857846544323
    onset: 0.5
    duration: 0.9422302934932969
    rise: 0.28109676350012097
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-bump-0
  object:
    shape: cylinder
    mass: 0.361264765165722
    friction: 0.7700319368879674
  sensor_noise: 1.0873051350579037
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 7.1664052548789225
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-1
  object:
    shape: cylinder
    mass: 0.4606773291364461
    friction: 1.1494198855767284
  sensor_noise: 1.8335824375927894
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 4.22681409391768
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-2
  object:
    shape: cylinder
    mass: 0.4597136891995699
    friction: 0.615825944589026
  sensor_noise: 1.0390714358646913
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 6.1866561837539145
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-3
  object:
    shape: cylinder
    mass: 0.2547995083061153
    friction: 0.7229792421844194
  sensor_noise: 0.8165201926845833
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 5.426433239244968
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-4
  object:
    shape: cylinder
    mass: 0.12982538804270974
    friction: 1.3097943715137244
  sensor_noise: 1.113939093702628
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 6.652180451354635
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-5
  object:
    shape: cylinder
    mass: 0.12521393336953465
    friction: 1.379070039064441
  sensor_noise: 0.8585064280602597
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 9.04345804547073
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-6
  object:
    shape: cylinder
    mass: 0.16122591942697134
    friction: 0.9777232557221974
  sensor_noise: 1.4581380885428046
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 5.459663010629396
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-7
  object:
    shape: cylinder
    mass: 0.40798397871522585
    friction: 0.9639317066543237
  sensor_noise: 0.7875267043350573
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 5.5696407038529845
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-8
  object:
    shape: cylinder
    mass: 0.4291107370990068
    friction: 0.5161962810390754
  sensor_noise: 1.7898260355279199
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 3.363201808864353
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-9
  object:
    shape: cylinder
    mass: 0.36240800726458167
    friction: 1.3638110367859335
  sensor_noise: 0.7253294908664757
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 7.6351389324977905
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-10
  object:
    shape: cylinder
    mass: 0.07940180569864293
    friction: 0.9488257665731893
  sensor_noise: 1.6018061576949076
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 8.228342343870965
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-11
  object:
    shape: cylinder
    mass: 0.38077327553283397
    friction: 1.3163549240533374
  sensor_noise: 1.2764962207152086
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 9.07426729795922
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-12
  object:
    shape: cylinder
    mass: 0.4674442155628425
    friction: 0.9596909936268201
  sensor_noise: 0.8110357795466672
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 8.430613454082117
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-13
  object:
    shape: cylinder
    mass: 0.32665256320293307
    friction: 1.3221649188377698
  sensor_noise: 1.8260599842478542
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 4.598653101457766
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-14
  object:
    shape: cylinder
    mass: 0.3032878052068321
    friction: 1.1373531899685592
  sensor_noise: 1.3100987411529017
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 9.149229080691399
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-15
  object:
    shape: cylinder
    mass: 0.32445057219674983
    friction: 1.4812332104133068
  sensor_noise: 0.6225917857911152
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 4.810554629446658
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-insist-0
  object:
    shape: cylinder
    mass: 0.31256696971550985
    friction: 0.6926851761864339
  sensor_noise: 1.7363030575495668
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.650077347996891
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 4.516474481348949
    tremor: 0.07780703172962965
    rate: 5.690703995850651
  label: back
  faults: []
- name: cylinder-insist-1
  object:
    shape: cylinder
    mass: 0.23680659166749773
    friction: 1.0962680346652687
  sensor_noise: 1.770667800354855
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.867192243399993
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 3.516756492535442
    tremor: 0.018810638988703828
    rate: 9.261265035481838
  label: back
  faults: []
- name: cylinder-insist-2
  object:
    shape: cylinder
    mass: 0.4683287508445231
    friction: 0.6388774683463764
  sensor_noise: 1.9750533778001675
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.050172045996618
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.174448453348903
    tremor: 0.057737068030186176
    rate: 4.530280303388029
  label: back
  faults: []
- name: cylinder-insist-3
  object:
    shape: cylinder
    mass: 0.3497148781283065
    friction: 1.3629543770797135
  sensor_noise: 1.074466944340279
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.8793814684001555
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 18.323666822895916
    tremor: 0.01171480742539763
    rate: 2.9539684482005084
  label: back
  faults: []
- name: cylinder-insist-4
  object:
    shape: cylinder
    mass: 0.12932821244527815
    friction: 0.8977094748397263
  sensor_noise: 0.7807421644391057
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.940411223011705
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 5.611060852694605
    tremor: 0.02453501551967591
    rate: 6.160268361120084
  label: back
  faults: []
- name: cylinder-insist-5
  object:
    shape: cylinder
    mass: 0.2161398140891505
    friction: 1.2080221178016348
  sensor_noise: 0.7951926798976312
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.238901222582857
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 10.790983647470247
    tremor: 0.00927165360704196
    rate: 3.015432246493531
  label: back
  faults: []
- name: cylinder-insist-6
  object:
    shape: cylinder
    mass: 0.223913566877604
    friction: 1.1490964368006424
  sensor_noise: 0.510466134971229
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.92066341309958
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 9.11485466510671
    tremor: 0.0658033461385714
    rate: 8.7403614064884
  label: back
  faults: []
- name: cylinder-insist-7
  object:
    shape: cylinder
    mass: 0.133243968287574
    friction: 1.3167537136123042
  sensor_noise: 0.6717724317964306
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.1525033451362265
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 18.029537940131355
    tremor: 0.07489650576284004
    rate: 8.953468544544453
  label: back
  faults: []
- name: cylinder-insist-8
  object:
    shape: cylinder
    mass: 0.11769595383230044
    friction: 0.5898428452370007
  sensor_noise: 0.649207334500991
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.165580100148068
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 5.562892272228199
    tremor: 0.026660230681005287
    rate: 3.187389510817429
  label: back
  faults: []
- name: cylinder-insist-9
  object:
    shape: cylinder
    mass: 0.26601321248173954
    friction: 1.4046864326874768
  sensor_noise: 1.2361763012966387
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.347637141043048
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 8.333192414630588
    tremor: 0.07883094843323726
    rate: 2.659165589617987
  label: back
  faults: []
- name: cylinder-insist-10
  object:
    shape: cylinder
    mass: 0.20548799631242753
    friction: 1.1641318374151743
  sensor_noise: 1.8037452433259418
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.138446382204375
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 19.58136941027362
    tremor: 0.01956703222977101
    rate: 5.407519750574225
  label: back
  faults: []
- name: cylinder-insist-11
  object:
    shape: cylinder
    mass: 0.4934650928057037
    friction: 0.7923303403657365
  sensor_noise: 0.7742708483995712
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.587687642345363
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.7366967881873676
    tremor: 0.029915377851612846
    rate: 8.066079760915963
  label: back
  faults: []
- name: cylinder-insist-12
  object:
    shape: cylinder
    mass: 0.17181677516756566
    friction: 0.9238039263232632
  sensor_noise: 1.935682970572988
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.621698323690403
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 19.567136023310233
    tremor: 0.07100895700327743
    rate: 2.7576117194074374
  label: back
  faults: []
- name: cylinder-insist-13
  object:
    shape: cylinder
    mass: 0.4845226543700619
    friction: 0.8845110632935765
  sensor_noise: 0.842574838788874
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.10355273017416
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 11.10671358642282
    tremor: 0.030534148372038813
    rate: 2.9198720834217244
  label: back
  faults: []
- name: cylinder-insist-14
  object:
    shape: cylinder
    mass: 0.4995086448495177
    friction: 1.0052955706338884
  sensor_noise: 1.607886122021903
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.733566674376391
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 8.738671219588491
    tremor: 0.07316593190395536
    rate: 7.2316617957921245
  label: back
  faults: []
- name: cylinder-insist-15
  object:
    shape: cylinder
    mass: 0.172656179923423
    friction: 0.7825503320104562
  sensor_noise: 0.9815535771422552
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.140502208414915
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 9.31341962600637
    tremor: 0.06105080135575044
    rate: 2.850245490609102
  label: back
  faults: []
- name: cylinder-approach-0
  object:
    shape: cylinder
    mass: 0.05665861089070892
    friction: 0.6741959800844174
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7720912711722953
    displacement:
    - -0.019334260136226106
    - -0.3255957864777383
    - -0.043713712740666655
    turn_deg:
    - -19.3369791908847
    - -2.6350695079197965
    - -68.9345777727176
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.1165577056970655
    onset: 1.9015984013281888
    duration: 1.7790337145130146
    rise: 0.45712369218554066
    off_axis_deg: 17.539797766181593
    tremor: 0.03591340305216064
  label: approach
  faults: []
- name: cylinder-approach-1
  object:
    shape: cylinder
    mass: 0.0947437915117598
    friction: 0.6342335944904767
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7892253350811127
    displacement:
    - -0.1924470540589183
    - -0.17076152425459556
    - -0.052416818985482554
    turn_deg:
    - -1.647488885871795
    - 3.0960785039820955
    - -54.14006742086312
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.732467055654138
    onset: 2.0869456688477923
    duration: 1.718043547784955
    rise: 0.5118600894349926
    off_axis_deg: 17.783036160435316
    tremor: 0.07680298677910564
  label: approach
  faults: []
- name: cylinder-approach-2
  object:
    shape: cylinder
    mass: 0.4110717829095365
    friction: 0.8391825775444824
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0181899173183144
    displacement:
    - 0.08076090349521661
    - 0.30513809677110476
    - -0.06795754920792578
    turn_deg:
    - -3.9050575690250517
    - 5.529374436784832
    - 39.008015036992845
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.701736084495924
    onset: 1.5956045128778464
    duration: 1.6778614061679642
    rise: 0.5871415216381468
    off_axis_deg: 18.012542274855676
    tremor: 0.027047720881735522
  label: approach
  faults: []
- name: cylinder-approach-3
  object:
    shape: cylinder
    mass: 0.3389690323691902
    friction: 0.861576075776821
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7987582019918174
    displacement:
    - -0.30292703534270354
    - 0.10161285599131009
    - -0.09936930005644044
    turn_deg:
    - -16.889500170104707
    - 9.63681234482951
    - -10.245077448616726
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.228398731891111
    onset: 1.3597933802144433
    duration: 1.477827020138803
    rise: 0.3314798996087681
    off_axis_deg: 3.2919466167538136
    tremor: 0.051508334344863606
  label: approach
  faults: []
- name: cylinder-approach-4
  object:
    shape: cylinder
    mass: 0.4442784092660684
    friction: 0.891074655147101
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.039112418401558
    displacement:
    - -0.12946888307162768
    - 0.43455176453530603
    - -0.13345296267277013
    turn_deg:
    - -0.11659155825061916
    - -0.6010776177400373
    - -29.042786157740117
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.271313194055743
    onset: 2.533360435697784
    duration: 1.346934054288202
    rise: 0.42119292491766214
    off_axis_deg: 0.42104174265858774
    tremor: 0.07622812599265878
  label: approach
  faults: []
- name: cylinder-approach-5
  object:
    shape: cylinder
    mass: 0.07964102686882696
    friction: 1.1406535441783936
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1867860752437345
    displacement:
    - -0.4130337691307799
    - 0.29859088336723105
    - -0.23506202166858092
    turn_deg:
    - 5.473696041803513
    - -2.419354721771708
    - -23.89283004179127
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.170956134600987
    onset: 2.0031634487727423
    duration: 1.891809879225039
    rise: 0.7390716822408747
    off_axis_deg: 5.762246493585064
    tremor: 0.052524637563400374
  label: approach
  faults: []
- name: cylinder-approach-6
  object:
    shape: cylinder
    mass: 0.17928465061937993
    friction: 1.2931279141851082
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9427282350448776
    displacement:
    - -0.3314767452491835
    - -0.4336543522182702
    - -0.019810726470235244
    turn_deg:
    - 12.545269688216498
    - -1.4106854972675344
    - 77.65096545417217
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.266245578726318
    duration: 1.6519047799469457
    rise: 0.44984507164939996
    off_axis_deg: 1.5040958400590365
    tremor: 0.06485298194794532
  label: approach
  faults: []
- name: cylinder-approach-7
  object:
    shape: cylinder
    mass: 0.0856147289017023
    friction: 1.1230168947899843
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7699630067425854
    displacement:
    - 0.35725531668674465
    - 0.18491579572969735
    - -0.05544237400874372
    turn_deg:
    - 4.378009635951437
    - -2.0236510341015674
    - -26.73410422972843
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.40241845036641
    onset: 2.196364927906852
    duration: 1.7084801310175524
    rise: 0.7700894116094408
    off_axis_deg: 17.033566581922926
    tremor: 0.014508975076857339
  label: approach
  faults: []
- name: cylinder-approach-8
  object:
    shape: cylinder
    mass: 0.21902269017703652
    friction: 0.5435787012806373
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7493289879240744
    displacement:
    - 0.03545124688962816
    - 0.23481468744125789
    - -0.07891346736075326
    turn_deg:
    - 25.562314425037375
    - 15.641478913105242
    - 63.724716235070105
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.220796067200398
    onset: 1.8908728123873373
    duration: 1.89793309385292
    rise: 0.41520429820773574
    off_axis_deg: 17.55473254644701
    tremor: 0.07159886320858333
  label: approach
  faults: []
- name: cylinder-approach-9
  object:
    shape: cylinder
    mass: 0.32487145262569
    friction: 1.3864833564844488
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9580476291111018
    displacement:
    - -0.3542287489366106
    - -0.03693958328559912
    - -0.26623216518784015
    turn_deg:
    - 6.767803520468055
    - 18.3049854077137
    - 45.79088398561248
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.5049998274363534
    onset: 1.5462721232364183
    duration: 1.8134511350384868
    rise: 0.726845398941192
    off_axis_deg: 17.22205263684087
    tremor: 0.04690799469137818
  label: approach
  faults: []
- name: cylinder-approach-10
  object:
    shape: cylinder
    mass: 0.4191882140723372
    friction: 0.6434185890793358
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9658574807793575
    displacement:
    - -0.14517001490354242
    - -0.1481677843855741
    - -0.31141885668689473
    turn_deg:
    - -22.765057771992762
    - 15.422380722116268
    - 46.382526434094586
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.3655380026738437
    onset: 1.9479346363285677
    duration: 1.8428196582548768
    rise: 0.6293091855741646
    off_axis_deg: 14.237908572472913
    tremor: 0.053094624444800544
  label: approach
  faults: []
- name: cylinder-approach-11
  object:
    shape: cylinder
    mass: 0.1375666430654514
    friction: 1.2353125824445574
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1097919133128575
    displacement:
    - -0.3597242232533689
    - -0.37720488045805006
    - 0.09689802250842545
    turn_deg:
    - 0.986313668524958
    - -8.396253534605723
    - 67.82503536005427
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.979753842202372
    onset: 1.9542487684715932
    duration: 1.537525254404651
    rise: 0.21227504207800663
    off_axis_deg: 4.606239023404046
    tremor: 0.000643481435964608
  label: approach
  faults: []
- name: cylinder-approach-12
  object:
    shape: cylinder
    mass: 0.12067523543070921
    friction: 0.7738971056480671
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1404226483642237
    displacement:
    - 0.29759187867623366
    - 0.1858715229160446
    - 0.282272081802343
    turn_deg:
    - -17.26633708580729
    - 19.095960936667808
    - 23.581419911155194
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.876354492899978
    onset: 2.5075499509066996
    duration: 1.5240047869165416
    rise: 0.5195517427615162
    off_axis_deg: 15.963963599538305
    tremor: 0.055293085424377754
  label: approach
  faults: []
- name: cylinder-approach-13
  object:
    shape: cylinder
    mass: 0.29154961250741696
    friction: 1.3660778553895938
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8854494815132098
    displacement:
    - 0.1812382207406215
    - -0.06259820057477944
    - -0.3337708199504771
    turn_deg:
    - -26.663657286147107
    - 7.447028668362995
    - 13.63392599380218
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.5687864537168172
    onset: 2.2481811569504333
    duration: 1.035316991999057
    rise: 0.23528425402057768
    off_axis_deg: 11.343765184704935
    tremor: 0.05537827870116896
  label: approach
  faults: []
- name: cylinder-approach-14
  object:
    shape: cylinder
    mass: 0.2769750940007257
    friction: 1.315693345416114
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9225380717560653
    displacement:
    - 0.3668038589127834
    - -0.06830019855962216
    - 0.19972611857744546
    turn_deg:
    - 6.0039624248510055
    - 2.2284444254934925
    - -88.39754662865741
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.084235656460166
    duration: 2.069177957615832
    rise: 0.6545575220092119
    off_axis_deg: 6.850069546154103
    tremor: 0.05014158897118149
  label: approach
  faults: []
- name: cylinder-approach-15
  object:
    shape: cylinder
    mass: 0.091766149920696
    friction: 1.106710608272532
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.753458885978311
    displacement:
    - 0.15264785682809787
    - -0.04998022709358111
    - 0.1521531997145163
    turn_deg:
    - 16.114274512220423
    - -15.6533395926144
    - -83.56928927913636
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.4981790451557617
    onset: 2.089595378096667
    duration: 1.5540236157463556
    rise: 0.2643715795225714
    off_axis_deg: 13.777742542371223
    tremor: 0.07382557107490066
  label: approach
  faults: []
- name: cylinder-sequence-front-up
  object:
    shape: cylinder
    mass: 0.186031087357664
    friction: 0.6228309266123271
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.8635103486495903
    onset: 0.5
    duration: 1.649934364738538
    rise: 0.24108900862609317
    off_axis_deg: 2.07137607615983
    tremor: 0.04976075077849732
  - kind: pull
    direction: up
    magnitude: 2.8712805813301214
    onset: 2.949934364738538
    duration: 1.5106163291838897
    rise: 0.5513134288896147
    off_axis_deg: 4.47388729437717
    tremor: 0.03396465144686855
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.260550693922427
    duration: 1.5097688513014482
    rise: 0.6748092894891133
    off_axis_deg: 3.0607021272203094
    tremor: 0.06358324347683253
  label: sequence
  faults: []
- name: cylinder-sequence-front-down
  object:
    shape: cylinder
    mass: 0.2611702930816669
    friction: 1.0895908211394394
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.2099026822824595
    onset: 0.5
    duration: 1.137695945057641
    rise: 0.2570801984133574
    off_axis_deg: 1.692033765399401
    tremor: 0.0010796549081176466
  - kind: pull
    direction: down
    magnitude: 1.6073325630277306
    onset: 2.4376959450576408
    duration: 1.718542271530439
    rise: 0.667700014482921
    off_axis_deg: 12.628697834565536
    tremor: 0.059195078306954654
  - kind: pull
    direction: back
    magnitude: 3.3393266354648787
    onset: 4.95623821658808
    duration: 1.8089042789349437
    rise: 0.5604423249394782
    off_axis_deg: 16.834066651101537
    tremor: 0.03892807486104855
  label: sequence
  faults: []
- name: cylinder-sequence-front-twist
  object:
    shape: cylinder
    mass: 0.23376906920714213
    friction: 1.464327839590032
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.667772824852789
    onset: 0.5
    duration: 2.0650583994505265
    rise: 0.5859123288341681
    off_axis_deg: 9.64156727436415
    tremor: 0.011855283893803135
  - kind: torque
    axis: -pitch
    magnitude: 0.01803999814480093
    onset: 3.3650583994505263
    duration: 1.4787934679471668
    rise: 0.38792919396090497
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0632603717330067
    onset: 5.643851867397693
    duration: 1.3075345817138475
    rise: 0.23605891283827352
    off_axis_deg: 17.264884634675674
    tremor: 0.07564982014932876
  label: sequence
  faults: []
- name: cylinder-sequence-front-bump
  object:
    shape: cylinder
    mass: 0.1723684129201568
    friction: 1.06698418324888
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.1626113925526567
    onset: 0.5
    duration: 1.4695421063388232
    rise: 0.43098194018131153
    off_axis_deg: 2.918793986294641
    tremor: 0.011728247976233667
  - kind: impulse
    direction: right
    magnitude: 8.546621128560837
    onset: 2.7695421063388235
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.583546664853085
    onset: 3.5895421063388238
    duration: 1.830636345209878
    rise: 0.5215056282369821
    off_axis_deg: 17.08383043690699
    tremor: 0.07163608869886852
  label: sequence
  faults: []
- name: cylinder-sequence-up-front
  object:
    shape: cylinder
    mass: 0.3706671591967991
    friction: 1.2941304854809075
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.0260581566419034
    onset: 0.5
    duration: 1.390864724439235
    rise: 0.3582619736604623
    off_axis_deg: 5.6277596763623645
    tremor: 0.07369697516971589
  - kind: pull
    direction: front
    magnitude: 2.482076831325592
    onset: 2.690864724439235
    duration: 1.434141044464507
    rise: 0.611945057827306
    off_axis_deg: 2.293808378214217
    tremor: 0.07343230028899593
  - kind: pull
    direction: back
    magnitude: 3.045236953576167
    onset: 4.925005768903742
    duration: 1.250748247215618
    rise: 0.24365928357908456
    off_axis_deg: 12.84586532866102
    tremor: 0.025126277041912965
  label: sequence
  faults: []
- name: cylinder-sequence-up-down
  object:
    shape: cylinder
    mass: 0.1834974564553536
    friction: 1.1416547356321496
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.077822735784508
    onset: 0.5
    duration: 2.0418570546225183
    rise: 0.6023333012675813
    off_axis_deg: 1.5163833692263196
    tremor: 0.07028036534045616
  - kind: pull
    direction: down
    magnitude: 4.521558232593892
    onset: 3.341857054622518
    duration: 1.8644700504645437
    rise: 0.6484831432469977
    off_axis_deg: 17.447420263601295
    tremor: 0.004272533434350123
  - kind: pull
    direction: back
    magnitude: 3.9138486964949375
    onset: 6.0063271050870615
    duration: 2.1056254430313155
    rise: 0.6101595309393573
    off_axis_deg: 1.531863168651888
    tremor: 0.01679975836644716
  label: sequence
  faults: []
- name: cylinder-sequence-up-twist
  object:
    shape: cylinder
    mass: 0.24111336072519135
    friction: 1.0592193770624154
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.0175572735053229
    onset: 0.5
    duration: 1.3814091952506562
    rise: 0.39854367547405467
    off_axis_deg: 5.795913124022829
    tremor: 0.07073695703861402
  - kind: torque
    axis: pitch
    magnitude: 0.015484812578339271
    onset: 2.681409195250656
    duration: 1.2082516794087006
    rise: 0.509605126403452
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.063655218303487
    onset: 4.689660874659356
    duration: 2.0751998026045415
    rise: 0.6829668704621533
    off_axis_deg: 13.449206886606033
    tremor: 0.030708048896996597
  label: sequence
  faults: []
- name: cylinder-sequence-up-bump
  object:
    shape: cylinder
    mass: 0.4625233084491784
    friction: 1.0354665801709153
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.9304682212540203
    onset: 0.5
    duration: 1.6052035815927304
    rise: 0.5289485266972175
    off_axis_deg: 7.599552470574132
    tremor: 0.03832449666046792
  - kind: impulse
    direction: down
    magnitude: 7.457907028322901
    onset: 2.9052035815927306
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.725203581592731
    duration: 1.6258741965853294
    rise: 0.2427897748244457
    off_axis_deg: 13.394872116096755
    tremor: 0.04464385515001016
  label: sequence
  faults: []
- name: cylinder-sequence-down-front
  object:
    shape: cylinder
    mass: 0.3703958405946936
    friction: 0.7246408490193119
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.541840139191145
    onset: 0.5
    duration: 1.9055396101622053
    rise: 0.4402880268568633
    off_axis_deg: 10.340158435036841
    tremor: 0.03773316706141095
  - kind: pull
    direction: front
    magnitude: 4.12767656182416
    onset: 3.205539610162205
    duration: 1.7933670569712274
    rise: 0.6312791227156862
    off_axis_deg: 6.560536735033489
    tremor: 0.01700599720892389
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.798906667133433
    duration: 1.6992391511241212
    rise: 0.45462496526112905
    off_axis_deg: 2.945680880453363
    tremor: 0.006622738962848524
  label: sequence
  faults: []
- name: cylinder-sequence-down-up
  object:
    shape: cylinder
    mass: 0.4522352881236691
    friction: 1.3403605134492862
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.0238535128047515
    onset: 0.5
    duration: 1.4107087843491135
    rise: 0.32603080539351675
    off_axis_deg: 15.38634001398443
    tremor: 0.03517524343153091
  - kind: pull
    direction: up
    magnitude: 2.03410274793625
    onset: 2.7107087843491136
    duration: 1.0918540454099255
    rise: 0.2099316378060509
    off_axis_deg: 10.249239898604554
    tremor: 0.07820845316221757
  - kind: pull
    direction: back
    magnitude: 2.325001685294578
    onset: 4.602562829759039
    duration: 1.1135490394130085
    rise: 0.3106805679593725
    off_axis_deg: 12.179696645005357
    tremor: 0.05596568124721137
  label: sequence
  faults: []
- name: cylinder-sequence-down-twist
  object:
    shape: cylinder
    mass: 0.19973793602409162
    friction: 0.8074710923552736
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.526473172705965
    onset: 0.5
    duration: 1.23246681900451
    rise: 0.35717302792361727
    off_axis_deg: 5.765173435484982
    tremor: 0.029391532727335294
  - kind: torque
    axis: yaw
    magnitude: 0.015375378270991127
    onset: 2.53246681900451
    duration: 1.5034106659665893
    rise: 0.426993214308871
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.485227534323835
    onset: 4.835877484971099
    duration: 1.676434082444234
    rise: 0.23092005097743262
    off_axis_deg: 16.542097143171024
    tremor: 0.019875290262615346
  label: sequence
  faults: []
- name: cylinder-sequence-down-bump
  object:
    shape: cylinder
    mass: 0.2022415382886409
    friction: 0.6929594914635462
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.003096016486975
    onset: 0.5
    duration: 1.651832053238004
    rise: 0.3475886928629318
    off_axis_deg: 3.7421618264543155
    tremor: 0.008707687712331333
  - kind: impulse
    direction: right
    magnitude: 5.239499407835997
    onset: 2.951832053238004
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.771832053238004
    duration: 1.5983749405519192
    rise: 0.517672800156903
    off_axis_deg: 15.862996362449302
    tremor: 0.044640177969885404
  label: sequence
  faults: []
- name: cylinder-sequence-twist-front
  object:
    shape: cylinder
    mass: 0.17775067275974993
    friction: 0.5031844628908115
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.023862632985697945
    onset: 0.5
    duration: 1.1599975137902179
    rise: 0.36934804602080756
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 1.3588801747463752
    onset: 2.459997513790218
    duration: 1.8476824195531545
    rise: 0.5568012181457356
    off_axis_deg: 8.735423649439895
    tremor: 0.04596031576923983
  - kind: pull
    direction: back
    magnitude: 3.7751376810903863
    onset: 5.1076799333433724
    duration: 1.6028439661740586
    rise: 0.7672102369884901
    off_axis_deg: 17.34212541025237
    tremor: 0.043403924015199914
  label: sequence
  faults: []
- name: cylinder-sequence-twist-up
  object:
    shape: cylinder
    mass: 0.1692590563438785
    friction: 1.3431671031173793
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.015865323286498697
    onset: 0.5
    duration: 1.2642363641647894
    rise: 0.4910820740905852
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 2.330543726402672
    onset: 2.564236364164789
    duration: 1.6412900021138128
    rise: 0.5398808865421915
    off_axis_deg: 3.812492376897232
    tremor: 0.011382748743546518
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.005526366278602
    duration: 1.4974435122190757
    rise: 0.24828838764296887
    off_axis_deg: 16.413641263345312
    tremor: 0.058357278183142104
  label: sequence
  faults: []
- name: cylinder-sequence-twist-down
  object:
    shape: cylinder
    mass: 0.4513634686500194
    friction: 0.855426277628617
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.026225576675351574
    onset: 0.5
    duration: 1.2136056312277759
    rise: 0.20178986301019033
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 3.0058832218069433
    onset: 2.513605631227776
    duration: 1.4505735426603459
    rise: 0.429195094987244
    off_axis_deg: 8.878275814652719
    tremor: 0.01788022247653184
  - kind: pull
    direction: back
    magnitude: 4.933489020076047
    onset: 4.764179173888122
    duration: 1.730654087337261
    rise: 0.25733222022923186
    off_axis_deg: 0.9266160687645275
    tremor: 0.05603520358862497
  label: sequence
  faults: []
- name: cylinder-sequence-twist-bump
  object:
    shape: cylinder
    mass: 0.418817592219385
    friction: 0.6083533334897154
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.033924115674253026
    onset: 0.5
    duration: 1.2801381088287005
    rise: 0.48413078989061115
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: impulse
    direction: front
    magnitude: 4.817007563402152
    onset: 2.5801381088287005
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.400138108828701
    duration: 1.3575415668957607
    rise: 0.40288246327261246
    off_axis_deg: 9.222526650002656
    tremor: 0.03035044572717622
  label: sequence
  faults: []
- name: cylinder-sequence-bump-front
  object:
    shape: cylinder
    mass: 0.13423091817921956
    friction: 0.9639093520587414
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 4.682202459033712
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 2.8267069724772234
    onset: 1.32
    duration: 2.0552717647020504
    rise: 0.7116615313548762
    off_axis_deg: 19.364355749042215
    tremor: 0.006511009831377255
  - kind: pull
    direction: back
    magnitude: 2.695452764349914
    onset: 4.1752717647020505
    duration: 1.461600508942268
    rise: 0.27853096596441485
    off_axis_deg: 14.76248541421442
    tremor: 0.012536143073809614
  label: sequence
  faults: []
- name: cylinder-sequence-bump-up
  object:
    shape: cylinder
    mass: 0.18243211276785726
    friction: 0.9935610296771235
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 7.221624392864961
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 3.627357864681276
    onset: 1.32
    duration: 1.6444719291266934
    rise: 0.5483648461966011
    off_axis_deg: 9.715646542638527
    tremor: 0.011134919090630576
  - kind: pull
    direction: back
    magnitude: 4.974841848391737
    onset: 3.7644719291266933
    duration: 1.651333543259279
    rise: 0.3812931149555677
    off_axis_deg: 15.896419643402426
    tremor: 0.021803845427330354
  label: sequence
  faults: []
- name: cylinder-sequence-bump-down
  object:
    shape: cylinder
    mass: 0.30255557685909285
    friction: 1.484152910040042
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 5.146355601029585
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 1.067611873564359
    onset: 1.32
    duration: 1.5538834052282355
    rise: 0.4595603596076516
    off_axis_deg: 5.232162955728374
    tremor: 0.022524964364412866
  - kind: pull
    direction: back
    magnitude: 4.331588255112629
    onset: 3.673883405228236
    duration: 1.4593665196287477
    rise: 0.6489422804304195
    off_axis_deg: 19.70001987283554
    tremor: 0.006799395316496097
  label: sequence
  faults: []
- name: cylinder-sequence-bump-twist
  object:
    shape: cylinder
    mass: 0.2524461390050326
    friction: 1.25872824071471
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 8.204355068159998
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: torque
    axis: -pitch
    magnitude: 0.033709960803209794
    onset: 1.32
    duration: 1.0973909186972233
    rise: 0.2695188040602597
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.433183627955039
    onset: 3.217390918697223
    duration: 1.4844976144965454
    rise: 0.33591524052680155
    off_axis_deg: 8.897466840148113
    tremor: 0.0373857931093817
  label: sequence
  faults: []
- name: octagonal_prism-back-0
  object:
    shape: octagonal_prism
    mass: 0.4657737128317518
    friction: 1.1322781804094106
  sensor_noise: 1.2765139839339534
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.809421592018374
    onset: 0.5
    duration: 1.4400787525306262
    rise: 0.35740888224009315
    off_axis_deg: 1.4903703789277944
    tremor: 0.0706562050346171
  label: back
  faults: []
- name: octagonal_prism-back-1
  object:
    shape: octagonal_prism
    mass: 0.3356838563740266
    friction: 1.0946752790910923
  sensor_noise: 1.4505999556256384
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.44787454693713
    onset: 0.5
    duration: 1.6729733143044299
    rise: 0.32582617113719003
    off_axis_deg: 17.184061914517518
    tremor: 0.030249907954453894
  label: back
  faults: []
- name: octagonal_prism-back-2
  object:
    shape: octagonal_prism
    mass: 0.28241944617277165
    friction: 0.77123009179476
  sensor_noise: 0.7624640072223632
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.129296991435305
    onset: 0.5
    duration: 1.6482452366685434
    rise: 0.43031571340572533
    off_axis_deg: 16.942320175396514
    tremor: 0.0641436054576782
  label: back
  faults: []
- name: octagonal_prism-back-3
  object:
    shape: octagonal_prism
    mass: 0.12330419661053067
    friction: 1.25354213095124
  sensor_noise: 0.8742033212393773
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.5851784690128157
    onset: 0.5
    duration: 2.042553460832508
    rise: 0.6856668255702362
    off_axis_deg: 19.51999471140496
    tremor: 0.0009123236209240737
  label: back
  faults: []
- name: octagonal_prism-back-4
  object:
    shape: octagonal_prism
    mass: 0.42792651275241794
    friction: 1.3796836380849575
  sensor_noise: 0.8655979890535002
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.3241156310234605
    onset: 0.5
    duration: 1.9053838293598546
    rise: 0.5725113899040856
    off_axis_deg: 3.901300634021694
    tremor: 0.004854229668536334
  label: back
  faults: []
- name: octagonal_prism-back-5
  object:
    shape: octagonal_prism
    mass: 0.2788802859530165
    friction: 0.9697797302674921
  sensor_noise: 1.2075418059074527
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.7830898248549927
    onset: 0.5
    duration: 1.9561209313430457
    rise: 0.6151904030876929
    off_axis_deg: 18.27575946640573
    tremor: 0.05152956288216408
  label: back
  faults: []
- name: octagonal_prism-back-6
  object:
    shape: octagonal_prism
    mass: 0.25909091607665147
    friction: 0.6311922049694747
  sensor_noise: 0.9938812502876085
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.5801967787752633
    onset: 0.5
    duration: 1.8210595422785292
    rise: 0.4871951039977374
    off_axis_deg: 4.373900498646284
    tremor: 0.06019633099710171
  label: back
  faults: []
- name: octagonal_prism-back-7
  object:
    shape: octagonal_prism
    mass: 0.27712413248408635
    friction: 1.2954068008254573
  sensor_noise: 1.7916203413028526
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.6408255237032545
    onset: 0.5
    duration: 1.6802195664927022
    rise: 0.7677451496226702
    off_axis_deg: 5.300343967393813
    tremor: 0.043315721463385026
  label: back
  faults: []
- name: octagonal_prism-back-8
  object:
    shape: octagonal_prism
    mass: 0.39166395043513663
    friction: 0.9269987073895257
  sensor_noise: 0.6051370546504915
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.7905027634264044
    onset: 0.5
    duration: 1.864428103095364
    rise: 0.7814445834042667
    off_axis_deg: 2.97193787515859
    tremor: 0.039225931173083095
  label: back
  faults: []
- name: octagonal_prism-back-9
  object:
    shape: octagonal_prism
    mass: 0.47034053476460297
    friction: 1.3186884552682159
  sensor_noise: 0.5866480969638318
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.020220514594152
    onset: 0.5
    duration: 1.753887534109547
    rise: 0.7360594665036897
    off_axis_deg: 7.0747476871337796
    tremor: 0.07088492700467558
  label: back
  faults: []
- name: octagonal_prism-back-10
  object:
    shape: octagonal_prism
    mass: 0.05534168093979832
    friction: 1.2462136081304875
  sensor_noise: 1.6378217242517397
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.128983369184686
    onset: 0.5
    duration: 1.4576629533252692
    rise: 0.6440814592132901
    off_axis_deg: 13.091754854777875
    tremor: 0.01565649761477041
  label: back
  faults: []
- name: octagonal_prism-back-11
  object:
    shape: octagonal_prism
    mass: 0.2949761764404178
    friction: 0.8173256649474341
  sensor_noise: 1.4932834587211532
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.7201657853997507
    onset: 0.5
    duration: 2.238755144024113
    rise: 0.7410402997994348
    off_axis_deg: 14.818135985205041
    tremor: 0.07077052490239312
  label: back
  faults: []
- name: octagonal_prism-back-12
  object:
    shape: octagonal_prism
    mass: 0.3893487141636022
    friction: 0.9352728126964147
  sensor_noise: 1.2552119123499823
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.835793786253451
    onset: 0.5
    duration: 1.8894340415535091
    rise: 0.4568709130510652
    off_axis_deg: 8.51292172571946
    tremor: 0.0439320984296252
  label: back
  faults: []
- name: octagonal_prism-back-13
  object:
    shape: octagonal_prism
    mass: 0.20680091764088127
    friction: 0.8174402390048788
  sensor_noise: 1.4440801009855297
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.207655188785711
    onset: 0.5
    duration: 1.7969857109840146
    rise: 0.7975123257387657
    off_axis_deg: 18.698804148170456
    tremor: 0.00550098357039098
  label: back
  faults: []
- name: octagonal_prism-back-14
  object:
    shape: octagonal_prism
    mass: 0.3193764191719798
    friction: 1.0412746233182446
  sensor_noise: 1.707106010542409
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.8407319592851685
    onset: 0.5
    duration: 1.2232722041258168
    rise: 0.3343195236689691
    off_axis_deg: 17.825897064316806
    tremor: 0.06875892950781966
  label: back
  faults: []
- name: octagonal_prism-back-15
  object:
    shape: octagonal_prism
    mass: 0.37503004861677947
    friction: 0.7011500371631362
  sensor_noise: 1.2160772800093178
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.444310807072199
    onset: 0.5
    duration: 1.8559072452775631
    rise: 0.7239283082548948
    off_axis_deg: 1.796569332827993
    tremor: 0.04561055275020733
  label: back
  faults: []
- name: octagonal_prism-front-0
  object:
    shape: octagonal_prism
    mass: 0.07814706204414827
    friction: 1.4292664249974052
  sensor_noise: 1.091822452425186
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.6717753582439343
    onset: 0.5
    duration: 1.667082131811593
    rise: 0.2756274451820506
    off_axis_deg: 13.079818460365797
    tremor: 0.02482217369545278
  label: front
  faults: []
- name: octagonal_prism-front-1
  object:
    shape: octagonal_prism
    mass: 0.0808633083215439
    friction: 1.12742693319337
  sensor_noise: 1.2032532671426823
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.568665511956198
    onset: 0.5
    duration: 1.850053768647783
    rise: 0.7984321871583082
    off_axis_deg: 2.7799037552047023
    tremor: 0.06586911598777774
  label: front
  faults: []
- name: octagonal_prism-front-2
  object:
    shape: octagonal_prism
    mass: 0.06331591139047499
    friction: 0.7609302357309654
  sensor_noise: 1.5553194973832007
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.108817068912795
    onset: 0.5
    duration: 1.4159313394573791
    rise: 0.309203875615562
    off_axis_deg: 2.019002900237521
    tremor: 0.07759298874922703
  label: front
  faults: []
- name: octagonal_prism-front-3
  object:
    shape: octagonal_prism
    mass: 0.05999183902799884
    friction: 0.9078086089124247
  sensor_noise: 0.6655810690801252
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.078423944584544
    onset: 0.5
    duration: 1.9199517737713392
    rise: 0.55177245597714
    off_axis_deg: 15.676376418202898
    tremor: 0.03129391750756584
  label: front
  faults: []
- name: octagonal_prism-front-4
  object:
    shape: octagonal_prism
    mass: 0.40101559751795834
    friction: 0.6664385446573365
  sensor_noise: 1.896025237797072
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.8913871415752523
    onset: 0.5
    duration: 1.6651911005195017
    rise: 0.6683820387815479
    off_axis_deg: 9.739977503999063
    tremor: 0.06971108735361231
  label: front
  faults: []
- name: octagonal_prism-front-5
  object:
    shape: octagonal_prism
    mass: 0.1481427676613431
    friction: 1.4121225402435424
  sensor_noise: 0.514444189723741
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.989183188226676
    onset: 0.5
    duration: 1.77153296915074
    rise: 0.3786620392726283
    off_axis_deg: 12.78316615096438
    tremor: 0.027100985749885773
  label: front
  faults: []
- name: octagonal_prism-front-6
  object:
    shape: octagonal_prism
    mass: 0.28127659115918624
    friction: 0.6288620861759707
  sensor_noise: 0.8369314008243612
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.3741295656640382
    onset: 0.5
    duration: 2.0649562784335203
    rise: 0.6324753599462243
    off_axis_deg: 18.294113152694106
    tremor: 0.018071732878919493
  label: front
  faults: []
- name: octagonal_prism-front-7
  object:
    shape: octagonal_prism
    mass: 0.12415186783056759
    friction: 0.8318824413655992
  sensor_noise: 1.8644115986991303
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.807405715704414
    onset: 0.5
    duration: 1.6086774705593943
    rise: 0.2689716485257747
    off_axis_deg: 11.96685262997324
    tremor: 0.010569135015000883
  label: front
  faults: []
- name: octagonal_prism-front-8
  object:
    shape: octagonal_prism
    mass: 0.38837957376760673
    friction: 1.0501570004606076
  sensor_noise: 0.8926653894978008
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.334964276533508
    onset: 0.5
    duration: 2.059801615067715
    rise: 0.7988590809191509
    off_axis_deg: 14.747959665557048
    tremor: 0.05674061232155865
  label: front
  faults: []
- name: octagonal_prism-front-9
  object:
    shape: octagonal_prism
    mass: 0.2502378871909402
    friction: 0.855739626527286
  sensor_noise: 1.9323103627148484
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.4181967718926738
    onset: 0.5
    duration: 1.758375464692822
    rise: 0.49152038453133845
    off_axis_deg: 7.32219405127897
    tremor: 0.06986451710314186
  label: front
  faults: []
- name: octagonal_prism-front-10
  object:
    shape: octagonal_prism
    mass: 0.2275271589025769
    friction: 0.7561452043322647
  sensor_noise: 0.6892784285886466
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.140018644415157
    onset: 0.5
    duration: 1.6193511775197587
    rise: 0.2812453470027536
    off_axis_deg: 3.3543709585041226
    tremor: 0.06162256232999729
  label: front
  faults: []
- name: octagonal_prism-front-11
  object:
    shape: octagonal_prism
    mass: 0.2900333012557655
    friction: 1.281521891952425
  sensor_noise: 0.6667869438926077
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.4886501359427573
    onset: 0.5
    duration: 1.7200103852458222
    rise: 0.44638858320211294
    off_axis_deg: 1.5112441880227045
    tremor: 0.054814509282507674
  label: front
  faults: []
- name: octagonal_prism-front-12
  object:
    shape: octagonal_prism
    mass: 0.11778252223661852
    friction: 1.0083811026930787
  sensor_noise: 1.1827683410855665
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.365688159502581
    onset: 0.5
    duration: 1.3612984766489489
    rise: 0.5127956142952086
    off_axis_deg: 7.024377878881658
    tremor: 0.06979061141191846
  label: front
  faults: []
- name: octagonal_prism-front-13
  object:
    shape: octagonal_prism
    mass: 0.29104618376934815
    friction: 0.9740808561385185
  sensor_noise: 0.6060357976788724
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.396293252849603
    onset: 0.5
    duration: 1.5356935428351004
    rise: 0.6838863109907332
    off_axis_deg: 6.853021671363814
    tremor: 0.06724648616838727
  label: front
  faults: []
- name: octagonal_prism-front-14
  object:
    shape: octagonal_prism
    mass: 0.34083593598987505
    friction: 0.9812220133177344
  sensor_noise: 1.4655878793410628
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.846294266529473
    onset: 0.5
    duration: 1.2327847279563182
    rise: 0.4293015306267385
    off_axis_deg: 11.854963265366617
    tremor: 0.028079676698406414
  label: front
  faults: []
- name: octagonal_prism-front-15
  object:
    shape: octagonal_prism
    mass: 0.4149340170446548
    friction: 1.4999471626066114
  sensor_noise: 1.1667739506679051
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.7217805582001846
    onset: 0.5
    duration: 1.7490427192291782
    rise: 0.26699077735043514
    off_axis_deg: 8.844598654291547
    tremor: 0.05884792764691027
  label: front
  faults: []
- name: octagonal_prism-up-0
  object:
    shape: octagonal_prism
    mass: 0.10621986748531873
    friction: 0.6607685399414804
  sensor_noise: 0.5073208818423391
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.7871026057582764
    onset: 0.5
    duration: 1.7559591915290818
    rise: 0.790463622794185
    off_axis_deg: 8.764883568814064
    tremor: 0.06396243519775496
  label: up
  faults: []
- name: octagonal_prism-up-1
  object:
    shape: octagonal_prism
    mass: 0.44798908883774413
    friction: 0.9556020145530509
  sensor_noise: 1.4705087619901078
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.6065417336691237
    onset: 0.5
    duration: 1.7514169990784487
    rise: 0.7373244207218386
    off_axis_deg: 10.196869324431761
    tremor: 0.026386726021528126
  label: up
  faults: []
- name: octagonal_prism-up-2
  object:
    shape: octagonal_prism
    mass: 0.1648385732183274
    friction: 0.8254732605277767
  sensor_noise: 1.5504499980351385
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.528022873914888
    onset: 0.5
    duration: 1.4792997018122414
    rise: 0.27300801584468454
    off_axis_deg: 19.51547640849954
    tremor: 0.07239280173789096
  label: up
  faults: []
- name: octagonal_prism-up-3
  object:
    shape: octagonal_prism
    mass: 0.18173682972280586
    friction: 0.7410693424557042
  sensor_noise: 1.7601522649360677
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.3801546352964817
    onset: 0.5
    duration: 1.401150440060285
    rise: 0.21254465104402467
    off_axis_deg: 3.727186166777887
    tremor: 0.04072545535473527
  label: up
  faults: []
- name: octagonal_prism-up-4
  object:
    shape: octagonal_prism
    mass: 0.3966498880016837
    friction: 1.0804181189000577
  sensor_noise: 0.6183020945044648
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.6297179736654748
    onset: 0.5
    duration: 1.7538188732414768
    rise: 0.5594607343475128
    off_axis_deg: 13.641282237996421
    tremor: 0.007981333109606439
  label: up
  faults: []
- name: octagonal_prism-up-5
  object:
    shape: octagonal_prism
    mass: 0.2593192383716074
    friction: 0.5599173562425018
  sensor_noise: 1.3647111189520182
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.3035203659585535
    onset: 0.5
    duration: 1.7666050035494987
    rise: 0.4501433571963442
    off_axis_deg: 0.32227966114226625
    tremor: 0.05736897550630655
  label: up
  faults: []
- name: octagonal_prism-up-6
  object:
    shape: octagonal_prism
    mass: 0.3461985018212126
    friction: 1.3371465062756704
  sensor_noise: 0.8079724221569846
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.4958754139200598
    onset: 0.5
    duration: 1.5720131418874077
    rise: 0.7345227916292447
    off_axis_deg: 2.0194775612283777
    tremor: 0.03867535275934109
  label: up
  faults: []
- name: octagonal_prism-up-7
  object:
    shape: octagonal_prism
    mass: 0.4700164722413924
    friction: 0.6208050858151113
  sensor_noise: 1.2684034496842531
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.2181006932155185
    onset: 0.5
    duration: 1.8827077399872123
    rise: 0.5903833487014146
    off_axis_deg: 7.262428650741734
    tremor: 0.0118889940332177
  label: up
  faults: []
- name: octagonal_prism-up-8
  object:
    shape: octagonal_prism
    mass: 0.44330051237031415
    friction: 0.9994278431801156
  sensor_noise: 1.9056331876276464
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.756456166628846
    onset: 0.5
    duration: 1.8111892054601442
    rise: 0.6071056274878226
    off_axis_deg: 15.138110007404181
    tremor: 0.06918132389327326
  label: up
  faults: []
- name: octagonal_prism-up-9
  object:
    shape: octagonal_prism
    mass: 0.39978343388708926
    friction: 1.461930836246655
  sensor_noise: 1.3388620486238887
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.3747773196660957
    onset: 0.5
    duration: 1.7672253083350355
    rise: 0.6802396456420692
    off_axis_deg: 0.847256267859553
    tremor: 0.06050776533951739
  label: up
  faults: []
- name: octagonal_prism-up-10
  object:
    shape: octagonal_prism
    mass: 0.46022250237480333
    friction: 0.9529272384039487
  sensor_noise: 0.7926107296123273
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.960282266298551
    onset: 0.5
    duration: 1.7619082310392071
    rise: 0.7566942782822681
    off_axis_deg: 2.5137465776642487
    tremor: 0.07450041100464473
  label: up
  faults: []
- name: octagonal_prism-up-11
  object:
    shape: octagonal_prism
    mass: 0.4591646523514907
    friction: 1.293933092714573
  sensor_noise: 1.5821735436681554
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.4556536814077647
    onset: 0.5
    duration: 1.2814011975106119
    rise: 0.4015242703993611
    off_axis_deg: 1.9520984805743624
    tremor: 0.07743451422558258
  label: up
  faults: []
- name: octagonal_prism-up-12
  object:
    shape: octagonal_prism
    mass: 0.34598661658731145
    friction: 1.2017611181220422
  sensor_noise: 1.6119508039159398
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.0169504933950293
    onset: 0.5
    duration: 1.3431754268212204
    rise: 0.32429066961209707
    off_axis_deg: 7.103565611571869
    tremor: 0.0446084402659546
  label: up
  faults: []
- name: octagonal_prism-up-13
  object:
    shape: octagonal_prism
    mass: 0.43612591405137124
    friction: 1.2069916464122141
  sensor_noise: 0.7918183573434274
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.2940563298254375
    onset: 0.5
    duration: 1.3511822309544668
    rise: 0.3038751584183006
    off_axis_deg: 8.60161180636853
    tremor: 0.021824112450517727
  label: up
  faults: []
- name: octagonal_prism-up-14
  object:
    shape: octagonal_prism
    mass: 0.3069069748413115
    friction: 1.1289411381148322
  sensor_noise: 1.7058864607996704
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.926528078562321
    onset: 0.5
    duration: 1.7753651697019737
    rise: 0.7889298167586536
    off_axis_deg: 6.360226518099137
    tremor: 0.041992586250214146
  label: up
  faults: []
- name: octagonal_prism-up-15
  object:
    shape: octagonal_prism
    mass: 0.27744897834067506
    friction: 0.8290730489481578
  sensor_noise: 0.924600924288939
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.311553656177825
    onset: 0.5
    duration: 1.9015470085782964
    rise: 0.7862180149685318
    off_axis_deg: 11.09819948144053
    tremor: 0.023830425475068664
  label: up
  faults: []
- name: octagonal_prism-down-0
  object:
    shape: octagonal_prism
    mass: 0.09945525447615094
    friction: 0.9235599114057287
  sensor_noise: 1.6539804801491333
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.4972486909686875
    onset: 0.5
    duration: 1.784920982404957
    rise: 0.7928631249900542
    off_axis_deg: 4.132172701297949
    tremor: 0.004126542536614082
  label: down
  faults: []
- name: octagonal_prism-down-1
  object:
    shape: octagonal_prism
    mass: 0.19869752626137976
    friction: 1.4779716930816367
  sensor_noise: 1.227176053607864
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.3392033331149826
    onset: 0.5
    duration: 1.2881092115885058
    rise: 0.34079260734469397
    off_axis_deg: 5.482389998898574
    tremor: 0.004747556620869089
  label: down
  faults: []
- name: octagonal_prism-down-2
  object:
    shape: octagonal_prism
    mass: 0.13316693946220676
    friction: 0.8582120766424386
  sensor_noise: 1.0731298153886137
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.918960433719599
    onset: 0.5
    duration: 1.6417077510244802
    rise: 0.5238973204228892
    off_axis_deg: 17.557169597203103
    tremor: 0.026334396826713888
  label: down
  faults: []
- name: octagonal_prism-down-3
  object:
    shape: octagonal_prism
    mass: 0.19681600632421153
    friction: 0.6074314322548925
  sensor_noise: 0.9588026546362076
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.126462459119322
    onset: 0.5
    duration: 1.3847929477490415
    rise: 0.4834497055996424
    off_axis_deg: 5.206161381137056
    tremor: 0.019786426616163703
  label: down
  faults: []
- name: octagonal_prism-down-4
  object:
    shape: octagonal_prism
    mass: 0.41263758129738
    friction: 1.4579637233625864
  sensor_noise: 1.378426734117642
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.00364945348643
    onset: 0.5
    duration: 1.217133375917063
    rise: 0.3787579873336301
    off_axis_deg: 5.9942676967113995
    tremor: 0.048992768053527404
  label: down
  faults: []
- name: octagonal_prism-down-5
  object:
    shape: octagonal_prism
    mass: 0.10191901196524265
    friction: 1.2227352387574726
  sensor_noise: 1.6516789615215477
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.2363010525593965
    onset: 0.5
    duration: 1.858346077552736
    rise: 0.7898065172341922
    off_axis_deg: 17.37953910170549
    tremor: 0.04215295200155806
  label: down
  faults: []
- name: octagonal_prism-down-6
  object:
    shape: octagonal_prism
    mass: 0.35803555524182384
    friction: 1.2667937016444883
  sensor_noise: 1.6544795759299866
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.447904326991351
    onset: 0.5
    duration: 1.5029596127069669
    rise: 0.41859370234738974
    off_axis_deg: 0.7518852830174505
    tremor: 0.030906193205508102
  label: down
  faults: []
- name: octagonal_prism-down-7
  object:
    shape: octagonal_prism
    mass: 0.2531959453178259
    friction: 0.6542979419356951
  sensor_noise: 0.7068458129626829
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.9011387057219356
    onset: 0.5
    duration: 1.5376824934907765
    rise: 0.24797918830755822
    off_axis_deg: 13.99784721460959
    tremor: 0.036942707200770586
  label: down
  faults: []
- name: octagonal_prism-down-8
  object:
    shape: octagonal_prism
    mass: 0.1424015099952685
    friction: 1.4579878563255932
  sensor_noise: 1.3839549806186966
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.0994583622826526
    onset: 0.5
    duration: 1.2902737090481158
    rise: 0.2380673480886539
    off_axis_deg: 6.351594107480352
    tremor: 0.0568756140097631
  label: down
  faults: []
- name: octagonal_prism-down-9
  object:
    shape: octagonal_prism
    mass: 0.2884392770128471
    friction: 0.5746111379853375
  sensor_noise: 1.879437352550854
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.6013106905154375
    onset: 0.5
    duration: 2.0545428212164247
    rise: 0.7251306005623366
    off_axis_deg: 17.231435981497565
    tremor: 0.06481041429349435
  label: down
  faults: []
- name: octagonal_prism-down-10
  object:
    shape: octagonal_prism
    mass: 0.48833147282038675
    friction: 0.5158692962636334
  sensor_noise: 1.7322561419572255
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.0739866166145093
    onset: 0.5
    duration: 1.6926513586081886
    rise: 0.4089030922290392
    off_axis_deg: 4.7390692547824
    tremor: 0.045921865622479484
  label: down
  faults: []
- name: octagonal_prism-down-11
  object:
    shape: octagonal_prism
    mass: 0.11352454559937528
    friction: 0.661351593678489
  sensor_noise: 0.5548617624499581
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.889866206502002
    onset: 0.5
    duration: 2.025008339260541
    rise: 0.7223249881910585
    off_axis_deg: 18.139908134894334
    tremor: 0.03701676122034248
  label: down
  faults: []
- name: octagonal_prism-down-12
  object:
    shape: octagonal_prism
    mass: 0.29612138535886673
    friction: 1.2956542071220136
  sensor_noise: 1.5951488319959164
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.1234188455953733
    onset: 0.5
    duration: 1.8079837660821192
    rise: 0.4262848813572343
    off_axis_deg: 19.185994625933
    tremor: 0.03976832771869492
  label: down
  faults: []
- name: octagonal_prism-down-13
  object:
    shape: octagonal_prism
    mass: 0.41190431276931244
    friction: 0.5425242845109927
  sensor_noise: 1.6967274740299096
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.3230159852691488
    onset: 0.5
    duration: 1.8492483522908376
    rise: 0.5051658029533324
    off_axis_deg: 18.917968517566223
    tremor: 0.01604093095344413
  label: down
  faults: []
- name: octagonal_prism-down-14
  object:
    shape: octagonal_prism
    mass: 0.13906174896908957
    friction: 0.8150741863335598
  sensor_noise: 1.946711723121299
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.4376881799618988
    onset: 0.5
    duration: 1.5077935359700025
    rise: 0.29447992513316845
    off_axis_deg: 8.440086896242944
    tremor: 0.019598192039144573
  label: down
  faults: []
- name: octagonal_prism-down-15
  object:
    shape: octagonal_prism
    mass: 0.4985891843795423
    friction: 0.6889995193622659
  sensor_noise: 0.712501604556419
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.846188640562569
    onset: 0.5
    duration: 2.1070918926115527
    rise: 0.7839320674695398
    off_axis_deg: 5.547997721800004
    tremor: 0.009132201971252148
  label: down
  faults: []
- name: octagonal_prism-joint_grasp-0
  object:
    shape: octagonal_prism
    mass: 0.33504913139689024
    friction: 1.291682573214019
  sensor_noise: 1.0417888191645501
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.32021274071418243
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0726182962354813
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-1
  object:
    shape: octagonal_prism
    mass: 0.10549804392626864
    friction: 0.6014615289982157
  sensor_noise: 0.6520052295473255
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3752568614785503
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05029919966039702
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-2
  object:
    shape: octagonal_prism
    mass: 0.4770746824032059
    friction: 0.6923645503993897
  sensor_noise: 1.4444346570754707
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4755193628063631
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04518709874704402
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-3
  object:
    shape: octagonal_prism
    mass: 0.2674982576401983
    friction: 1.1583323076383896
  sensor_noise: 1.5176870730455014
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1721009427764893
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07850210827480791
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-4
  object:
    shape: octagonal_prism
    mass: 0.39290479209656937
    friction: 1.2442029620048167
  sensor_noise: 1.761431756355651
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4048173277436289
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09603102868786327
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-5
  object:
    shape: octagonal_prism
    mass: 0.33197871742299395
    friction: 0.652777274092415
  sensor_noise: 1.953819979071188
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4573191846708454
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.035501958104858566
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-6
  object:
    shape: octagonal_prism
    mass: 0.33748760111240306
    friction: 0.5551009762386863
  sensor_noise: 1.654477648981205
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.40437923795377595
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06123803798190024
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-7
  object:
    shape: octagonal_prism
    mass: 0.3246011574600749
    friction: 0.7219362600632874
  sensor_noise: 0.6608148597971447
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.334432361441108
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0879362738677674
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-8
  object:
    shape: octagonal_prism
    mass: 0.1207925305085994
    friction: 1.3409640790230835
  sensor_noise: 0.6635564872953319
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.36856094677693463
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03445461696074486
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-9
  object:
    shape: octagonal_prism
    mass: 0.4589949369493187
    friction: 1.3330837758780971
  sensor_noise: 1.0911959489615286
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.489274574977527
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.025723858572718267
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-10
  object:
    shape: octagonal_prism
    mass: 0.48992862031364354
    friction: 0.5368832223094242
  sensor_noise: 1.1247223218537816
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.23609013027961617
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09527828782574613
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-11
  object:
    shape: octagonal_prism
    mass: 0.1823581082450867
    friction: 1.2825831622851545
  sensor_noise: 1.047414858125013
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4651870395110159
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07436968493408413
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-12
  object:
    shape: octagonal_prism
    mass: 0.09036208516819373
    friction: 1.1142064243661935
  sensor_noise: 0.9078445803292399
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.43786453738063
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.023022345155146312
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-13
  object:
    shape: octagonal_prism
    mass: 0.1402713670842665
    friction: 0.771357705109055
  sensor_noise: 1.9195538253898041
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.40922137619646837
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08049052995074156
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-14
  object:
    shape: octagonal_prism
    mass: 0.31530157130224257
    friction: 1.3014199105931923
  sensor_noise: 0.9389605584571385
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.18833405267360145
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06211302536241693
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-15
  object:
    shape: octagonal_prism
    mass: 0.2260984010563042
    friction: 1.4185346535346455
  sensor_noise: 1.6094660963738001
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3086455714943087
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09709479790794026
  label: joint_grasp
  faults: []
- name: octagonal_prism-twist-0
  object:
    shape: octagonal_prism
    mass: 0.11805669543445163
    friction: 0.6150321302003908
  sensor_noise: 1.4655081720807015
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.029308289112421407
    onset: 0.5
    duration: 1.6746069702502764
    rise: 0.5283400428339248
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-1
  object:
    shape: octagonal_prism
    mass: 0.36768916968540233
    friction: 1.121605535989473
  sensor_noise: 1.926320031468104
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.03387895676898872
    onset: 0.5
    duration: 1.5256926859174906
    rise: 0.33108999832219743
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-2
  object:
    shape: octagonal_prism
    mass: 0.21412636521879974
    friction: 0.670216995064326
  sensor_noise: 1.2343636549585448
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.01781559056363141
    onset: 0.5
    duration: 1.401110813613287
    rise: 0.2578612692742911
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-3
  object:
    shape: octagonal_prism
    mass: 0.0758363470014753
    friction: 1.1141879733115405
  sensor_noise: 0.7420148410281109
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.018478100975294207
    onset: 0.5
    duration: 0.9789739518306111
    rise: 0.2771662200258226
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-4
  object:
    shape: octagonal_prism
    mass: 0.21977322462068055
    friction: 0.8246097329027633
  sensor_noise: 1.4488683614867819
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.019621901585082525
    onset: 0.5
    duration: 1.4397033986713137
    rise: 0.3213881536145717
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-5
  object:
    shape: octagonal_prism
    mass: 0.1654187349414907
    friction: 1.3525075983295891
  sensor_noise: 1.2796910916074395
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.014455706095477479
    onset: 0.5
    duration: 1.568997448823326
    rise: 0.5124385589302844
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-6
  object:
    shape: octagonal_prism
    mass: 0.32356063388288214
    friction: 1.3900579685812584
  sensor_noise: 0.9557832644564095
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.013841995959965412
    onset: 0.5
    duration: 1.3567911001842274
    rise: 0.425116624794344
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-7
  object:
    shape: octagonal_prism
    mass: 0.4576010861269948
    friction: 1.3881968880364375
  sensor_noise: 0.5522198562089533
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.02542926221740391
    onset: 0.5
    duration: 1.3939129127378143
    rise: 0.5367120873466835
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-8
  object:
    shape: octagonal_prism
    mass: 0.23085869557514338
    friction: 0.5548279905855695
  sensor_noise: 0.9071122047046405
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.010638013492791977
    onset: 0.5
    duration: 1.5919194432346013
    rise: 0.43558623138853836
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-9
  object:
    shape: octagonal_prism
    mass: 0.16350815376756325
    friction: 0.6157226347407059
  sensor_noise: 0.6898609029894827
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.02541558345579506
    onset: 0.5
    duration: 1.4287024044552892
    rise: 0.3214315526073105
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-10
  object:
    shape: octagonal_prism
    mass: 0.4412735380358259
    friction: 0.6202298170566869
  sensor_noise: 1.303433363902577
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.026528382378678918
    onset: 0.5
    duration: 1.273952609441244
    rise: 0.5437835283059405
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-11
  object:
    shape: octagonal_prism
    mass: 0.40726677699850167
    friction: 1.392358391339236
  sensor_noise: 1.9957360608122279
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.03398484760135156
    onset: 0.5
    duration: 1.3346852236944984
    rise: 0.4770993246801847
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-12
  object:
    shape: octagonal_prism
    mass: 0.4948773175476707
    friction: 0.8807349489946696
  sensor_noise: 0.7620402255443559
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.01876834136459476
    onset: 0.5
    duration: 1.2686623952544467
    rise: 0.35798918519853995
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-13
  object:
    shape: octagonal_prism
    mass: 0.40739456693045434
    friction: 1.4345789855540512
  sensor_noise: 1.9873124514969338
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.03880054970634503
    onset: 0.5
    duration: 1.0584193408491132
    rise: 0.4539720595445223
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-14
  object:
    shape: octagonal_prism
    mass: 0.250272658778219
    friction: 0.7572054600221753
  sensor_noise: 1.5918097715832027
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.03749314785548685
    onset: 0.5
    duration: 1.4553906543247561
    rise: 0.5651259848910144
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-15
  object:
    shape: octagonal_prism
    mass: 0.18023209770385962
    friction: 0.6916593933590824
  sensor_noise: 1.3940024015218955
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.015783024109859125
    onset: 0.5
    duration: 1.0967676249080294
    rise: 0.3496305029782917
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-bump-0
  object:
    shape: octagonal_prism
    mass: 0.08013754721998248
    friction: 0.9725166155520594
  sensor_noise: 0.5927294293450642
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 5.1105890329865495
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-1
  object:
    shape: octagonal_prism
    mass: 0.19202417734890498
    friction: 0.7688707696194943
  sensor_noise: 0.5063683164215814
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 9.189405653224643
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-2
  object:
    shape: octagonal_prism
    mass: 0.4235358994468474
    friction: 0.8569183642377933
  sensor_noise: 1.4819048612771368
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 8.760382658434716
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-3
  object:
    shape: octagonal_prism
    mass: 0.3521380753247723
    friction: 1.3397243435775734
  sensor_noise: 0.5410189262085316
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 7.616067253245069
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-4
  object:
    shape: octagonal_prism
    mass: 0.18869838819434998
    friction: 1.4828484460246258
  sensor_noise: 1.582501402565955
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 6.745514650123903
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-5
  object:
    shape: octagonal_prism
    mass: 0.36800753228779004
    friction: 1.0130006704327266
  sensor_noise: 0.6017789436729964
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 8.046510606155351
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-6
  object:
    shape: octagonal_prism
    mass: 0.49210459647758237
    friction: 1.3585782229333276
  sensor_noise: 0.8405013724491504
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 9.109459295294457
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-7
  object:
    shape: octagonal_prism
    mass: 0.22300153768976932
    friction: 0.7414628508799495
  sensor_noise: 0.9694315506100486
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 5.731433400749651
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-8
  object:
    shape: octagonal_prism
    mass: 0.24202615884482498
    friction: 1.025926292911616
  sensor_noise: 1.0359468137012187
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 8.83248674018436
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-9
  object:
    shape: octagonal_prism
    mass: 0.4132468817159323
    friction: 0.8510371018471145
  sensor_noise: 0.5981569353908928
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 9.908455863771799
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-10
  object:
    shape: octagonal_prism
    mass: 0.17723983510029528
    friction: 1.1883667117117787
  sensor_noise: 0.6039663152168511
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 7.183849635783064
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-11
  object:
    shape: octagonal_prism
    mass: 0.32542555937474593
    friction: 1.2502237992422456
  sensor_noise: 1.1991721974087886
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 3.5586174833823865
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-12
  object:
    shape: octagonal_prism
    mass: 0.1112695116534689
    friction: 0.6385933464853636
  sensor_noise: 1.5912283037827994
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 4.343734665342149
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-13
  object:
    shape: octagonal_prism
    mass: 0.29715549254897317
    friction: 1.1094953381323132
  sensor_noise: 1.289170425661061
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 7.057505932055655
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-14
  object:
    shape: octagonal_prism
    mass: 0.14892565296456356
    friction: 1.161589287187219
  sensor_noise: 1.2701427476670208
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 7.85493874262308
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-15
  object:
    shape: octagonal_prism
    mass: 0.408125908657449
    friction: 0.8797582931795612
  sensor_noise: 1.9881021298515889
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 9.809627689690346
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-insist-0
  object:
    shape: octagonal_prism
    mass: 0.37683428795076324
    friction: 0.6268555938471976
  sensor_noise: 1.337512705519334
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.32599548705366
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 5.263183224757673
    tremor: 0.012161610038700603
    rate: 8.858728242868878
  label: back
  faults: []
- name: octagonal_prism-insist-1
  object:
    shape: octagonal_prism
    mass: 0.395549102996898
    friction: 1.2736351862104227
  sensor_noise: 0.594453717054621
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.380789769520341
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 16.856180150194135
    tremor: 0.07450128145265099
    rate: 7.239673961315469
  label: back
  faults: []
- name: octagonal_prism-insist-2
  object:
    shape: octagonal_prism
    mass: 0.28235961296954265
    friction: 1.0369252653134948
  sensor_noise: 1.8945505170132753
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.88675157002398
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 1.4272267212385525
    tremor: 0.03860770272725733
    rate: 9.526929647080236
  label: back
  faults: []
- name: octagonal_prism-insist-3
  object:
    shape: octagonal_prism
    mass: 0.21283356910352114
    friction: 0.9160400411785088
  sensor_noise: 1.6915213723117168
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.838839237831547
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 9.618998623735015
    tremor: 0.034985281955038625
    rate: 6.896792786133003
  label: back
  faults: []
- name: octagonal_prism-insist-4
  object:
    shape: octagonal_prism
    mass: 0.1196521474114126
    friction: 0.8786964140724174
  sensor_noise: 1.5890029370404062
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.507749543805643
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 4.779194661787445
    tremor: 8.211821627582161e-05
    rate: 4.041233590764714
  label: back
  faults: []
- name: octagonal_prism-insist-5
  object:
    shape: octagonal_prism
    mass: 0.45683591780614946
    friction: 1.1373340308842548
  sensor_noise: 0.6047518035028892
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.416278621382242
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 16.115458065792158
    tremor: 0.005984000745982403
    rate: 7.384693827077735
  label: back
  faults: []
- name: octagonal_prism-insist-6
  object:
    shape: octagonal_prism
    mass: 0.21786293521111938
    friction: 1.4116401862496541
  sensor_noise: 1.7015997444814877
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.731531104184771
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 9.96808942453658
    tremor: 0.03592272821665375
    rate: 8.655316144985102
  label: back
  faults: []
- name: octagonal_prism-insist-7
  object:
    shape: octagonal_prism
    mass: 0.4764226049837952
    friction: 0.7778209195515199
  sensor_noise: 0.732303083128809
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.253223459344683
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 15.916692399776526
    tremor: 0.05508371827378968
    rate: 6.638807466538858
  label: back
  faults: []
- name: octagonal_prism-insist-8
  object:
    shape: octagonal_prism
    mass: 0.4666013252694732
    friction: 1.1697819211408844
  sensor_noise: 1.3524770539123843
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.089648952699178
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 6.652003934856305
    tremor: 0.010721289781987187
    rate: 7.830612259373237
  label: back
  faults: []
- name: octagonal_prism-insist-9
  object:
    shape: octagonal_prism
    mass: 0.3978423979044228
    friction: 1.1441020625793468
  sensor_noise: 1.6059208137161196
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.557092452688924
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 2.612074593576925
    tremor: 0.012496034477490401
    rate: 8.469768419599902
  label: back
  faults: []
- name: octagonal_prism-insist-10
  object:
    shape: octagonal_prism
    mass: 0.4086381401074079
    friction: 1.151661563575189
  sensor_noise: 1.7594262671153467
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.582672097260296
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.351950787135502
    tremor: 0.030741666896899406
    rate: 8.693534699208698
  label: back
  faults: []
- name: octagonal_prism-insist-11
  object:
    shape: octagonal_prism
    mass: 0.23713491902191214
    friction: 0.9086925016979529
  sensor_noise: 0.5327794553023639
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.706466696647738
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 15.884980239921056
    tremor: 0.024608114938981088
    rate: 4.968021467166959
  label: back
  faults: []
- name: octagonal_prism-insist-12
  object:
    shape: octagonal_prism
    mass: 0.30112989662571077
    friction: 1.0884711388214048
  sensor_noise: 0.7926992149444889
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.702826564605092
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 6.274928117472176
    tremor: 0.03171340255494425
    rate: 8.124653905684326
  label: back
  faults: []
- name: octagonal_prism-insist-13
  object:
    shape: octagonal_prism
    mass: 0.3694774165563645
    friction: 1.3575424918741097
  sensor_noise: 1.1689578166286376
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.163182089560303
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.888610788167629
    tremor: 0.014297656260350457
    rate: 8.834800482961924
  label: back
  faults: []
- name: octagonal_prism-insist-14
  object:
    shape: octagonal_prism
    mass: 0.3584072321365677
    friction: 1.1338727428623194
  sensor_noise: 1.4490521411838366
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.725260129167188
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 15.219593426719262
    tremor: 0.05652146986372527
    rate: 2.411255462076853
  label: back
  faults: []
- name: octagonal_prism-insist-15
  object:
    shape: octagonal_prism
    mass: 0.4276985778610594
    friction: 0.9773640727984186
  sensor_noise: 1.9028532766568544
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.5647567823096376
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 3.9835720530399032
    tremor: 0.007176702624552877
    rate: 8.54399538348209
  label: back
  faults: []
- name: octagonal_prism-approach-0
  object:
    shape: octagonal_prism
    mass: 0.34668466784075513
    friction: 0.7988475936386809
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7891936636656686
    displacement:
    - 0.048888742497344005
    - -0.13958872833357602
    - 0.148334443118562
    turn_deg:
    - -1.8154391626990487
    - -0.7640776552977634
    - 79.62496650702144
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.887088869114738
    onset: 1.6539271961760873
    duration: 2.1873350724964515
    rise: 0.7562564220214647
    off_axis_deg: 5.829463577866947
    tremor: 0.043314475251662786
  label: approach
  faults: []
- name: octagonal_prism-approach-1
  object:
    shape: octagonal_prism
    mass: 0.2274926642727782
    friction: 0.7130282937668878
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8899151421527133
    displacement:
    - -0.25342117296655264
    - 0.13647853164942414
    - -0.06168569765218761
    turn_deg:
    - 8.697266894692373
    - -0.6643432177524735
    - 28.21232760841491
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.840875690543019
    onset: 1.9103099162932269
    duration: 1.5682050168113948
    rise: 0.3848764379131543
    off_axis_deg: 1.1279647463765419
    tremor: 0.06600941732906844
  label: approach
  faults: []
- name: octagonal_prism-approach-2
  object:
    shape: octagonal_prism
    mass: 0.20704687826752133
    friction: 1.0102859401467772
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.820868349532361
    displacement:
    - -0.13020233452841556
    - -0.22925379631189163
    - -0.1096779569076009
    turn_deg:
    - -5.060347404955348
    - -2.0353197597870376
    - 54.577107372897615
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.5132064050293734
    onset: 1.452523360031905
    duration: 1.9251763492637848
    rise: 0.7752126833393664
    off_axis_deg: 5.3922432143004
    tremor: 0.039353460362597285
  label: approach
  faults: []
- name: octagonal_prism-approach-3
  object:
    shape: octagonal_prism
    mass: 0.4826390047816577
    friction: 0.7154102938374441
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8172908739856216
    displacement:
    - 0.06684615935437754
    - -0.28471281362904477
    - -0.21519751513225197
    turn_deg:
    - 8.265212347885061
    - 15.33269533258315
    - -56.396772111948856
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.641465233578708
    onset: 2.0107494922925273
    duration: 2.2596225010032955
    rise: 0.7894283927743038
    off_axis_deg: 2.3006555431965237
    tremor: 0.0025478590538372805
  label: approach
  faults: []
- name: octagonal_prism-approach-4
  object:
    shape: octagonal_prism
    mass: 0.4756901673039739
    friction: 0.9924016266552207
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1601999049847902
    displacement:
    - -0.5154109661607161
    - -0.10878459495735313
    - -0.27461805887930946
    turn_deg:
    - 12.03942741579763
    - -7.507621777603538
    - 64.95700440651683
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.216174949718242
    onset: 2.4747132384027104
    duration: 1.793304880095615
    rise: 0.5688679749815329
    off_axis_deg: 8.290997067569803
    tremor: 0.04652895268500433
  label: approach
  faults: []
- name: octagonal_prism-approach-5
  object:
    shape: octagonal_prism
    mass: 0.2904027712732721
    friction: 0.7536812336662447
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9911430559482498
    displacement:
    - -0.37194419482530044
    - -0.09144729209325425
    - 0.23610532977109863
    turn_deg:
    - 27.056655359091497
    - 1.8845683438634262
    - -2.0352403840565643
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.555104188654293
    onset: 2.05683026686502
    duration: 1.249746952338498
    rise: 0.25045315435722343
    off_axis_deg: 7.5463766594182236
    tremor: 0.009485339264380608
  label: approach
  faults: []
- name: octagonal_prism-approach-6
  object:
    shape: octagonal_prism
    mass: 0.12407503119373872
    friction: 1.2148765831268973
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7672332461693155
    displacement:
    - 0.17710734549625662
    - -0.07909457721153113
    - -0.2762667263172137
    turn_deg:
    - -9.232944391167411
    - 26.374901261306437
    - 19.95161331905861
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.652178208547593
    onset: 1.7305039236467814
    duration: 1.8364491387129025
    rise: 0.6200244338000506
    off_axis_deg: 17.56439546319581
    tremor: 0.06209568964929626
  label: approach
  faults: []
- name: octagonal_prism-approach-7
  object:
    shape: octagonal_prism
    mass: 0.3357306185861995
    friction: 1.4082159115438864
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1035791658953187
    displacement:
    - -0.360455194580681
    - 0.21952902189030402
    - 0.08735552704755918
    turn_deg:
    - 0.4932315944053195
    - 0.5057283527818266
    - 39.51289349649633
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.123526280505996
    onset: 2.2938609924227524
    duration: 1.5328790718444003
    rise: 0.4806959425761235
    off_axis_deg: 4.561927503132259
    tremor: 0.0001886430761582858
  label: approach
  faults: []
- name: octagonal_prism-approach-8
  object:
    shape: octagonal_prism
    mass: 0.2223449845415329
    friction: 0.8546264562252114
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8139532358488013
    displacement:
    - 0.1589348489343915
    - -0.25347569351940863
    - -0.010453237929161785
    turn_deg:
    - -21.102788199837757
    - 21.271403947987356
    - 45.432775310096844
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.806911385230439
    duration: 1.3051056680838113
    rise: 0.38768187041978797
    off_axis_deg: 4.231990321016474
    tremor: 0.04735285041629315
  label: approach
  faults: []
- name: octagonal_prism-approach-9
  object:
    shape: octagonal_prism
    mass: 0.2762177548940035
    friction: 1.1053627186115231
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9736267595238858
    displacement:
    - 0.11802795063015685
    - 0.14498136922446828
    - -0.31612687681714363
    turn_deg:
    - -5.662393590165297
    - 14.922109684834556
    - -43.99348171652573
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.5547141588198277
    duration: 1.8307823866547506
    rise: 0.6088007533948315
    off_axis_deg: 17.184336485530174
    tremor: 0.048362404833848106
  label: approach
  faults: []
- name: octagonal_prism-approach-10
  object:
    shape: octagonal_prism
    mass: 0.4513506037047769
    friction: 0.7583376022490124
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0401087348578042
    displacement:
    - -0.46843865140569085
    - -0.06289204900175847
    - 0.06411570001669636
    turn_deg:
    - 3.9118812427760807
    - 6.504244124559057
    - 6.028740185230035
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.016655041808533
    onset: 2.4498583075262634
    duration: 1.2129280318972961
    rise: 0.2710854816651488
    off_axis_deg: 13.681990535813231
    tremor: 0.07560070163610484
  label: approach
  faults: []
- name: octagonal_prism-approach-11
  object:
    shape: octagonal_prism
    mass: 0.29887024590795763
    friction: 0.6402475585812578
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.897690096356043
    displacement:
    - -0.021031023663975728
    - 0.02076741227998867
    - 0.2736946857244962
    turn_deg:
    - -9.949042517768975
    - 24.773104452794097
    - 30.980997537991826
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.074232583295729
    onset: 1.7744558719986876
    duration: 1.3982698735278047
    rise: 0.5160175229230881
    off_axis_deg: 1.9514704858334375
    tremor: 0.004472448267434794
  label: approach
  faults: []
- name: octagonal_prism-approach-12
  object:
    shape: octagonal_prism
    mass: 0.30035824403272093
    friction: 0.9114897462431312
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1630738147245374
    displacement:
    - -0.2120650439135542
    - 0.21707841206917639
    - 0.2906423025969631
    turn_deg:
    - -2.369845626670388
    - 8.233493983329373
    - 34.00058237567838
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.8218738327893576
    onset: 2.48952040434626
    duration: 1.6696937729176753
    rise: 0.26810044010380374
    off_axis_deg: 4.074896882986154
    tremor: 0.03237665158248286
  label: approach
  faults: []
- name: octagonal_prism-approach-13
  object:
    shape: octagonal_prism
    mass: 0.28306026414061086
    friction: 0.8437936553311406
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1186355074953231
    displacement:
    - 0.1354611389325878
    - -0.4464834679479595
    - -0.03392984590341692
    turn_deg:
    - -1.466073972836585
    - 7.6928427396044246
    - -74.10319059855749
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.965099858985351
    onset: 2.53354532561323
    duration: 1.7658289546816621
    rise: 0.36356818685278997
    off_axis_deg: 3.5037114442840878
    tremor: 0.04663689524354397
  label: approach
  faults: []
- name: octagonal_prism-approach-14
  object:
    shape: octagonal_prism
    mass: 0.11725567150233115
    friction: 1.072472672106958
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7761493551136005
    displacement:
    - 0.22423123659172034
    - -0.15862399847103967
    - 0.23913207444701218
    turn_deg:
    - 24.789566242361154
    - -6.673143390449392
    - 78.17350132312797
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.6019709436514242
    onset: 1.4541362902309753
    duration: 2.0356447671147664
    rise: 0.550969634399615
    off_axis_deg: 11.172090734443499
    tremor: 0.060850154751107076
  label: approach
  faults: []
- name: octagonal_prism-approach-15
  object:
    shape: octagonal_prism
    mass: 0.27453273598692307
    friction: 1.2531300076301144
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9476404829307399
    displacement:
    - 0.33026257405037
    - 0.10609692722727056
    - 0.09742999829390184
    turn_deg:
    - -0.7638395230021211
    - -10.82604399323895
    - -86.07820834427683
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.091483979419519
    onset: 2.157874578962404
    duration: 1.4707434199869316
    rise: 0.6295628623298581
    off_axis_deg: 10.223513668482337
    tremor: 0.04702116429831754
  label: approach
  faults: []
- name: octagonal_prism-sequence-front-up
  object:
    shape: octagonal_prism
    mass: 0.0950263994031753
    friction: 0.5066965851824781
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.919866503581541
    onset: 0.5
    duration: 1.60398598432009
    rise: 0.5002472156424749
    off_axis_deg: 10.469090233768792
    tremor: 0.006821581320165721
  - kind: pull
    direction: up
    magnitude: 4.121429918627928
    onset: 2.90398598432009
    duration: 1.5689670481130265
    rise: 0.3064159589690501
    off_axis_deg: 10.34057855589346
    tremor: 0.015320182666787875
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.272953032433116
    duration: 1.5540941079896073
    rise: 0.29360452371185336
    off_axis_deg: 0.08077015471755322
    tremor: 0.04733857895736443
  label: sequence
  faults: []
- name: octagonal_prism-sequence-front-down
  object:
    shape: octagonal_prism
    mass: 0.3893533389125717
    friction: 0.7844839723848848
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.8602151393159412
    onset: 0.5
    duration: 1.5443264760860962
    rise: 0.5328915137338593
    off_axis_deg: 12.938405211405913
    tremor: 0.042361329483981996
  - kind: pull
    direction: down
    magnitude: 4.002844054537825
    onset: 2.8443264760860965
    duration: 1.7309419136793576
    rise: 0.32847186083423696
    off_axis_deg: 0.036544881853832756
    tremor: 0.012530653636174565
  - kind: pull
    direction: back
    magnitude: 3.5302183713608364
    onset: 5.375268389765454
    duration: 1.8414029401132073
    rise: 0.5123023585520611
    off_axis_deg: 3.8490351030140735
    tremor: 0.028788550047096465
  label: sequence
  faults: []
- name: octagonal_prism-sequence-front-twist
  object:
    shape: octagonal_prism
    mass: 0.1504783435002312
    friction: 1.010076062092978
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.4238616425430437
    onset: 0.5
    duration: 1.6957381782348464
    rise: 0.6131578989353256
    off_axis_deg: 16.912775988105825
    tremor: 0.011212829057913841
  - kind: torque
    axis: -yaw
    magnitude: 0.03583420040800409
    onset: 2.9957381782348467
    duration: 1.2434292422178848
    rise: 0.5927470432721955
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.438483018257848
    onset: 5.039167420452731
    duration: 1.4781442562806908
    rise: 0.3915825824368627
    off_axis_deg: 10.035626227154374
    tremor: 0.03190482885035565
  label: sequence
  faults: []
- name: octagonal_prism-sequence-front-bump
  object:
    shape: octagonal_prism
    mass: 0.3696354458753618
    friction: 0.8882733798925294
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.4852379125675288
    onset: 0.5
    duration: 1.3420378773752375
    rise: 0.37477974057218927
    off_axis_deg: 2.5758315539434506
    tremor: 0.030534232314911505
  - kind: impulse
    direction: up
    magnitude: 9.885254874952548
    onset: 2.6420378773752375
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.3238482665093514
    onset: 3.462037877375238
    duration: 1.9446126592875699
    rise: 0.571340046450157
    off_axis_deg: 10.855983575227754
    tremor: 0.04109031854582449
  label: sequence
  faults: []
- name: octagonal_prism-sequence-up-front
  object:
    shape: octagonal_prism
    mass: 0.4510039364299118
    friction: 0.6058962462374947
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.002966670492012
    onset: 0.5
    duration: 1.9244843295392429
    rise: 0.5925054863118071
    off_axis_deg: 5.931943663327807
    tremor: 0.04640479251325948
  - kind: pull
    direction: front
    magnitude: 3.7750829007535374
    onset: 3.2244843295392425
    duration: 2.109575089174485
    rise: 0.7612245547335528
    off_axis_deg: 12.694055206368207
    tremor: 0.039915353405931844
  - kind: pull
    direction: back
    magnitude: 2.5626168722933316
    onset: 6.134059418713727
    duration: 1.7584432926294284
    rise: 0.4932976710101917
    off_axis_deg: 17.71642737798624
    tremor: 0.05670454827933851
  label: sequence
  faults: []
- name: octagonal_prism-sequence-up-down
  object:
    shape: octagonal_prism
    mass: 0.3506426411600956
    friction: 0.9752838783918641
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.5381723321190126
    onset: 0.5
    duration: 1.393750396618975
    rise: 0.5353008731879298
    off_axis_deg: 1.2263543053500325
    tremor: 0.0007982072294557252
  - kind: pull
    direction: down
    magnitude: 4.662940384933031
    onset: 2.693750396618975
    duration: 1.6747764587300786
    rise: 0.4019685330422072
    off_axis_deg: 14.522956992793148
    tremor: 0.026397035606761685
  - kind: pull
    direction: back
    magnitude: 3.7477276328680036
    onset: 5.168526855349054
    duration: 1.7709994179928996
    rise: 0.708513070481877
    off_axis_deg: 11.738255712813423
    tremor: 0.03390495546410563
  label: sequence
  faults: []
- name: octagonal_prism-sequence-up-twist
  object:
    shape: octagonal_prism
    mass: 0.09167287290519345
    friction: 0.5321273835156363
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.72151364094683
    onset: 0.5
    duration: 2.1800906300711294
    rise: 0.7501275692003289
    off_axis_deg: 9.360097330043352
    tremor: 0.022585307749762685
  - kind: torque
    axis: -roll
    magnitude: 0.03248055525342466
    onset: 3.480090630071129
    duration: 1.3781983509702491
    rise: 0.43943574375749206
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.658288981041378
    duration: 1.5144413916588564
    rise: 0.210990871002165
    off_axis_deg: 10.811291517134606
    tremor: 0.02448136602711083
  label: sequence
  faults: []
- name: octagonal_prism-sequence-up-bump
  object:
    shape: octagonal_prism
    mass: 0.4016099577649177
    friction: 0.8859388907624764
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.4078259750581577
    onset: 0.5
    duration: 1.9674421607097683
    rise: 0.6831244700339052
    off_axis_deg: 18.786661632689157
    tremor: 0.010060516692418702
  - kind: impulse
    direction: back
    magnitude: 7.078213093596424
    onset: 3.267442160709768
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.895780721597667
    onset: 4.087442160709768
    duration: 1.6005242823532393
    rise: 0.6269453170357131
    off_axis_deg: 6.950165142680699
    tremor: 0.03748460922589942
  label: sequence
  faults: []
- name: octagonal_prism-sequence-down-front
  object:
    shape: octagonal_prism
    mass: 0.157321448115042
    friction: 1.1218848632722176
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.9212438204224052
    onset: 0.5
    duration: 1.5282459631051313
    rise: 0.2735803635266084
    off_axis_deg: 6.200460022153398
    tremor: 0.008462521199407992
  - kind: pull
    direction: front
    magnitude: 3.1778248207015634
    onset: 2.8282459631051315
    duration: 1.6159999878542717
    rise: 0.7479056101510277
    off_axis_deg: 19.010847391701635
    tremor: 0.07833838282024998
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.244245950959403
    duration: 1.1060425977166632
    rise: 0.27811783756548
    off_axis_deg: 6.618774868410354
    tremor: 0.05679427152781214
  label: sequence
  faults: []
- name: octagonal_prism-sequence-down-up
  object:
    shape: octagonal_prism
    mass: 0.4634610714857659
    friction: 1.1168459150777958
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.2976433156854843
    onset: 0.5
    duration: 2.124163633580052
    rise: 0.7180944620435445
    off_axis_deg: 4.244510463464475
    tremor: 0.07393147404338432
  - kind: pull
    direction: up
    magnitude: 3.4361102421526812
    onset: 3.4241636335800516
    duration: 1.691367762597419
    rise: 0.5770685056758919
    off_axis_deg: 19.39077211033703
    tremor: 0.030280117627468295
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.91553139617747
    duration: 1.4353611243239421
    rise: 0.5087594883461015
    off_axis_deg: 13.307179162721724
    tremor: 0.06152836679596188
  label: sequence
  faults: []
- name: octagonal_prism-sequence-down-twist
  object:
    shape: octagonal_prism
    mass: 0.44707338575412026
    friction: 1.2736762512650512
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.3426877090094163
    onset: 0.5
    duration: 1.2971747385217718
    rise: 0.32419503796072247
    off_axis_deg: 5.8785868867287405
    tremor: 0.030032492880291493
  - kind: torque
    axis: -roll
    magnitude: 0.014427104809443855
    onset: 2.5971747385217716
    duration: 1.058286822515052
    rise: 0.4268445905594479
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.2355937425290233
    onset: 4.455461561036824
    duration: 1.4826529009710148
    rise: 0.5267745222756395
    off_axis_deg: 3.04016007952266
    tremor: 0.07682543023611425
  label: sequence
  faults: []
- name: octagonal_prism-sequence-down-bump
  object:
    shape: octagonal_prism
    mass: 0.317670259042716
    friction: 0.5878375268318659
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.9855823512796835
    onset: 0.5
    duration: 2.0554804908935145
    rise: 0.6591466771738902
    off_axis_deg: 11.264130154854987
    tremor: 0.0687351495586737
  - kind: impulse
    direction: front
    magnitude: 4.444586519988991
    onset: 3.3554804908935143
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.588219800902809
    onset: 4.175480490893515
    duration: 1.67317327930416
    rise: 0.43629300875127247
    off_axis_deg: 9.21246351789695
    tremor: 0.02609488250886062
  label: sequence
  faults: []
- name: octagonal_prism-sequence-twist-front
  object:
    shape: octagonal_prism
    mass: 0.3231540750075372
    friction: 1.0622148145769064
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.021659100396142723
    onset: 0.5
    duration: 1.2501978432057497
    rise: 0.40311044028294857
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 2.484770293066463
    onset: 2.5501978432057495
    duration: 1.4510065871886524
    rise: 0.600496219765901
    off_axis_deg: 6.937968522485479
    tremor: 0.06927778163697236
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.801204430394402
    duration: 2.196394892410661
    rise: 0.7400728973880359
    off_axis_deg: 7.7574929327702495
    tremor: 0.05991414167862098
  label: sequence
  faults: []
- name: octagonal_prism-sequence-twist-up
  object:
    shape: octagonal_prism
    mass: 0.2526068607078016
    friction: 1.103731326201847
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.018892683083676524
    onset: 0.5
    duration: 1.0259180268708648
    rise: 0.39407255089110216
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 3.259646747143262
    onset: 2.325918026870865
    duration: 1.7837378213944262
    rise: 0.37289225062524745
    off_axis_deg: 16.176943505969238
    tremor: 0.009137673718352399
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.909655848265291
    duration: 1.8897085930517301
    rise: 0.4573180606946856
    off_axis_deg: 3.293984688451652
    tremor: 0.03988722336898135
  label: sequence
  faults: []
- name: octagonal_prism-sequence-twist-down
  object:
    shape: octagonal_prism
    mass: 0.1525895496623034
    friction: 1.2592514832449093
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.023226016705031584
    onset: 0.5
    duration: 1.0696303188228242
    rise: 0.2877929812093043
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 3.9115996083188813
    onset: 2.369630318822824
    duration: 1.2980338408260217
    rise: 0.465572999345167
    off_axis_deg: 0.6417499872909604
    tremor: 0.06644315354924686
  - kind: pull
    direction: back
    magnitude: 4.294507808197769
    onset: 4.467664159648845
    duration: 1.9633721859848752
    rise: 0.7011302383848217
    off_axis_deg: 8.480827157115511
    tremor: 0.0471809029815722
  label: sequence
  faults: []
- name: octagonal_prism-sequence-twist-bump
  object:
    shape: octagonal_prism
    mass: 0.3803015556683898
    friction: 0.6353564501917024
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.02840520240610306
    onset: 0.5
    duration: 1.309048020167802
    rise: 0.3614176310296328
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: impulse
    direction: up
    magnitude: 9.074090426748025
    onset: 2.609048020167802
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.737465645238861
    onset: 3.4290480201678024
    duration: 1.8178102197834765
    rise: 0.525292387618196
    off_axis_deg: 9.861992446175554
    tremor: 0.020778028726252566
  label: sequence
  faults: []
- name: octagonal_prism-sequence-bump-front
  object:
    shape: octagonal_prism
    mass: 0.28736486879203504
    friction: 0.6338701125766365
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 6.503725067903684
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 3.343318183079658
    onset: 1.32
    duration: 1.61682541499552
    rise: 0.7273027242308736
    off_axis_deg: 1.1800267406866927
    tremor: 0.07029130917648457
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.7368254149955202
    duration: 1.777146986347629
    rise: 0.7133794977351611
    off_axis_deg: 13.872031801754197
    tremor: 0.002931549659585837
  label: sequence
  faults: []
- name: octagonal_prism-sequence-bump-up
  object:
    shape: octagonal_prism
    mass: 0.2831274901723791
    friction: 1.197907908024793
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 9.062687882943067
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 1.3649005668458734
    onset: 1.32
    duration: 1.4467680728864318
    rise: 0.2640196684170999
    off_axis_deg: 15.974192472347092
    tremor: 0.0010840717367132768
  - kind: pull
    direction: back
    magnitude: 3.307654047925498
    onset: 3.5667680728864317
    duration: 1.839956941337
    rise: 0.541376407107063
    off_axis_deg: 0.02432386178397694
    tremor: 0.04268374973970423
  label: sequence
  faults: []
- name: octagonal_prism-sequence-bump-down
  object:
    shape: octagonal_prism
    mass: 0.16050886625579544
    friction: 1.2647444350704216
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 6.228092136447383
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 2.1419659137414206
    onset: 1.32
    duration: 1.8571580415277398
    rise: 0.6983471817309836
    off_axis_deg: 2.1783123049673914
    tremor: 0.05427751552384591
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.9771580415277397
    duration: 1.7436293402653331
    rise: 0.26013695571450557
    off_axis_deg: 6.482480354534315
    tremor: 0.005085448640113537
  label: sequence
  faults: []
- name: octagonal_prism-sequence-bump-twist
  object:
    shape: octagonal_prism
    mass: 0.14519465390893604
    friction: 0.7055998806244224
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 5.086519080581552
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: torque
    axis: roll
    magnitude: 0.025247428596775784
    onset: 1.32
    duration: 1.4830340250790333
    rise: 0.5474615087421131
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.603034025079033
    duration: 2.0810522541947267
    rise: 0.7772985174406797
    off_axis_deg: 8.260111978841751
    tremor: 0.008655924353703562
  label: sequence
  faults: []
- name: triangular_prism-back-0
  object:
    shape: triangular_prism
    mass: 0.23988896957166855
    friction: 0.8600174844704581
  sensor_noise: 1.666796475699416
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.3864694499395274
    onset: 0.5
    duration: 1.8818181644471836
    rise: 0.5886247508107698
    off_axis_deg: 19.107198022879295
    tremor: 0.037777282855247875
  label: back
  faults: []
- name: triangular_prism-back-1
  object:
    shape: triangular_prism
    mass: 0.3608451492945
    friction: 0.5433272328436154
  sensor_noise: 0.85090830144504
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.4985472886754687
    onset: 0.5
    duration: 1.1449422958129254
    rise: 0.20280750886188645
    off_axis_deg: 4.834406966551976
    tremor: 0.023029288521484767
  label: back
  faults: []
- name: triangular_prism-back-2
  object:
    shape: triangular_prism
    mass: 0.3214661769739648
    friction: 1.4341355651007475
  sensor_noise: 0.9537727941663281
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.4682748024190206
    onset: 0.5
    duration: 1.230961190228628
    rise: 0.385942473395644
    off_axis_deg: 10.761781218772995
    tremor: 0.04845361162476161
  label: back
  faults: []
- name: triangular_prism-back-3
  object:
    shape: triangular_prism
    mass: 0.4201867618030574
    friction: 0.7988934570243287
  sensor_noise: 1.0213535793854807
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.128820731012416
    onset: 0.5
    duration: 1.8123524783486855
    rise: 0.3917009482914475
    off_axis_deg: 5.609448860853556
    tremor: 0.03444887538371326
  label: back
  faults: []
- name: triangular_prism-back-4
  object:
    shape: triangular_prism
    mass: 0.10087373866209709
    friction: 0.9048141668471343
  sensor_noise: 1.1388984946192164
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.7036120743556027
    onset: 0.5
    duration: 1.5212089219951253
    rise: 0.6931112593467808
    off_axis_deg: 10.166621327063861
    tremor: 0.05304548701122367
  label: back
  faults: []
- name: triangular_prism-back-5
  object:
    shape: triangular_prism
    mass: 0.28627311963154534
    friction: 0.9719483296687186
  sensor_noise: 0.7661831041477951
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.3402522644313755
    onset: 0.5
    duration: 1.3126353825697525
    rise: 0.31828700256474063
    off_axis_deg: 10.03700189363078
    tremor: 0.03264483198957385
  label: back
  faults: []
- name: triangular_prism-back-6
  object:
    shape: triangular_prism
    mass: 0.13230694997501635
    friction: 0.5472351558184969
  sensor_noise: 1.898361342146183
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.028872037282451
    onset: 0.5
    duration: 1.3251795658701182
    rise: 0.3507722021184998
    off_axis_deg: 17.12532891152258
    tremor: 0.036382396414247314
  label: back
  faults: []
- name: triangular_prism-back-7
  object:
    shape: triangular_prism
    mass: 0.4048151614634053
    friction: 1.4825623002096684
  sensor_noise: 1.5963109366564998
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.29361240155856
    onset: 0.5
    duration: 1.4680945494681656
    rise: 0.3320492004087383
    off_axis_deg: 8.952091400352042
    tremor: 0.03678181522009383
  label: back
  faults: []
- name: triangular_prism-back-8
  object:
    shape: triangular_prism
    mass: 0.3041144460904763
    friction: 0.6197419585081992
  sensor_noise: 0.559987202277346
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.5082822377020864
    onset: 0.5
    duration: 1.345292832449495
    rise: 0.4861987423329264
    off_axis_deg: 19.57465043603721
    tremor: 0.06039295038233537
  label: back
  faults: []
- name: triangular_prism-back-9
  object:
    shape: triangular_prism
    mass: 0.2524388742404364
    friction: 1.265806182416412
  sensor_noise: 1.194011287830225
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.564445356276176
    onset: 0.5
    duration: 2.059151662935332
    rise: 0.6512538201310142
    off_axis_deg: 17.050208205066248
    tremor: 0.077977617403676
  label: back
  faults: []
- name: triangular_prism-back-10
  object:
    shape: triangular_prism
    mass: 0.48821877681008535
    friction: 0.7138853992030633
  sensor_noise: 0.8816877495841532
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.5472641942746774
    onset: 0.5
    duration: 1.7389465939926043
    rise: 0.27513635938157366
    off_axis_deg: 1.7153204707079017
    tremor: 0.0015397780535974447
  label: back
  faults: []
- name: triangular_prism-back-11
  object:
    shape: triangular_prism
    mass: 0.37598506002978777
    friction: 0.8572443685192399
  sensor_noise: 1.1367426258493125
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.617826235672707
    onset: 0.5
    duration: 1.3715206449083883
    rise: 0.3465953671744717
    off_axis_deg: 10.513262281875527
    tremor: 0.06728413049536502
  label: back
  faults: []
- name: triangular_prism-back-12
  object:
    shape: triangular_prism
    mass: 0.371542067341644
    friction: 1.2477209757116174
  sensor_noise: 1.9956363304027462
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.033429823406702
    onset: 0.5
    duration: 1.6099057598860318
    rise: 0.22944068048703936
    off_axis_deg: 2.9846628503882378
    tremor: 0.002504341749535817
  label: back
  faults: []
- name: triangular_prism-back-13
  object:
    shape: triangular_prism
    mass: 0.31961863106475075
    friction: 0.9885478100421344
  sensor_noise: 0.8598483887416808
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.6470955853684064
    onset: 0.5
    duration: 1.7074562034109357
    rise: 0.2970842050537509
    off_axis_deg: 10.38902996377179
    tremor: 0.04738008223862365
  label: back
  faults: []
- name: triangular_prism-back-14
  object:
    shape: triangular_prism
    mass: 0.2312403251048083
    friction: 0.7154006736705196
  sensor_noise: 0.7584432437581176
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.0289541992067193
    onset: 0.5
    duration: 1.5191266129803696
    rise: 0.2829389657179431
    off_axis_deg: 7.926352092735809
    tremor: 0.06174654853148653
  label: back
  faults: []
- name: triangular_prism-back-15
  object:
    shape: triangular_prism
    mass: 0.07534982147581387
    friction: 1.2184863128459824
  sensor_noise: 0.9469057714252551
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.791251768906273
    onset: 0.5
    duration: 1.0325237501844773
    rise: 0.2056382168322977
    off_axis_deg: 19.89365909572124
    tremor: 0.043248353006929426
  label: back
  faults: []
- name: triangular_prism-front-0
  object:
    shape: triangular_prism
    mass: 0.46165446762719226
    friction: 1.2429842009499519
  sensor_noise: 0.6160745241789674
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.7896558718619815
    onset: 0.5
    duration: 1.7832726577390257
    rise: 0.7612892404591374
    off_axis_deg: 14.03408976084662
    tremor: 0.01025661457793725
  label: front
  faults: []
- name: triangular_prism-front-1
  object:
    shape: triangular_prism
    mass: 0.37132389194864507
    friction: 1.490793935564525
  sensor_noise: 0.9416334396214612
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.0249873428426262
    onset: 0.5
    duration: 1.5480333981696446
    rise: 0.5652333378674188
    off_axis_deg: 3.716949444314821
    tremor: 0.002661941562334906
  label: front
  faults: []
- name: triangular_prism-front-2
  object:
    shape: triangular_prism
    mass: 0.41676782818375246
    friction: 1.1525975543637887
  sensor_noise: 1.0209811843502852
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.432953291450491
    onset: 0.5
    duration: 1.4748099626704043
    rise: 0.48176798308577223
    off_axis_deg: 11.820126971790245
    tremor: 0.019630475345709258
  label: front
  faults: []
- name: triangular_prism-front-3
  object:
    shape: triangular_prism
    mass: 0.3979596184212962
    friction: 0.9611293567725289
  sensor_noise: 1.449047138777597
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.0362401067477167
    onset: 0.5
    duration: 1.340223066963629
    rise: 0.4206489196374724
    off_axis_deg: 18.13923087391587
    tremor: 0.02371957498918678
  label: front
  faults: []
- name: triangular_prism-front-4
  object:
    shape: triangular_prism
    mass: 0.45979508911878253
    friction: 0.6075102311919317
  sensor_noise: 1.0501908854863027
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.7717035484035675
    onset: 0.5
    duration: 1.4013784839920573
    rise: 0.3370360038413801
    off_axis_deg: 10.604149182662404
    tremor: 0.07456145416477121
  label: front
  faults: []
- name: triangular_prism-front-5
  object:
    shape: triangular_prism
    mass: 0.395966247271756
    friction: 1.3471010555933915
  sensor_noise: 1.936401154357186
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.6949449173792552
    onset: 0.5
    duration: 1.6601172194038887
    rise: 0.7317948001776338
    off_axis_deg: 12.850194369468026
    tremor: 0.011414622144303808
  label: front
  faults: []
- name: triangular_prism-front-6
  object:
    shape: triangular_prism
    mass: 0.34834140276829845
    friction: 1.3939323593709085
  sensor_noise: 1.4806453162405546
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.420031163724775
    onset: 0.5
    duration: 1.8254270581885217
    rise: 0.5395949114952823
    off_axis_deg: 0.5776435088723897
    tremor: 0.0638494364972848
  label: front
  faults: []
- name: triangular_prism-front-7
  object:
    shape: triangular_prism
    mass: 0.0990685037107821
    friction: 1.2148643382237512
  sensor_noise: 1.1478747712683117
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.818313112730639
    onset: 0.5
    duration: 1.3417529853755883
    rise: 0.3860210291377815
    off_axis_deg: 14.12071881973732
    tremor: 0.07993271798002202
  label: front
  faults: []
- name: triangular_prism-front-8
  object:
    shape: triangular_prism
    mass: 0.054562831508262855
    friction: 1.075175199682631
  sensor_noise: 1.176646379802406
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.5229386012374837
    onset: 0.5
    duration: 1.8458294807713511
    rise: 0.5680923113263827
    off_axis_deg: 12.027486477271061
    tremor: 0.0718633828513571
  label: front
  faults: []
- name: triangular_prism-front-9
  object:
    shape: triangular_prism
    mass: 0.23362317039647568
    friction: 1.2625403308478802
  sensor_noise: 0.9126164928526211
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.5803910065768658
    onset: 0.5
    duration: 1.5302841839466519
    rise: 0.4726056386661301
    off_axis_deg: 1.097273564605028
    tremor: 0.020967349491473195
  label: front
  faults: []
- name: triangular_prism-front-10
  object:
    shape: triangular_prism
    mass: 0.20357231600526188
    friction: 0.6178164032582585
  sensor_noise: 1.288088427368653
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.2354139413806253
    onset: 0.5
    duration: 1.3507385102078968
    rise: 0.4176814035593921
    off_axis_deg: 7.609693647400286
    tremor: 0.06034930860269633
  label: front
  faults: []
- name: triangular_prism-front-11
  object:
    shape: triangular_prism
    mass: 0.10455861026264528
    friction: 0.9393794077188651
  sensor_noise: 1.9861211511205341
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.6968558928651887
    onset: 0.5
    duration: 1.7149331851370129
    rise: 0.48234458206899317
    off_axis_deg: 0.3624375921019962
    tremor: 0.06979190284279307
  label: front
  faults: []
- name: triangular_prism-front-12
  object:
    shape: triangular_prism
    mass: 0.41132444800336304
    friction: 0.8356971115182573
  sensor_noise: 1.1652282127459492
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.1477753332020244
    onset: 0.5
    duration: 1.4445568871973324
    rise: 0.4502061393157669
    off_axis_deg: 10.322797223454712
    tremor: 0.05757919565438411
  label: front
  faults: []
- name: triangular_prism-front-13
  object:
    shape: triangular_prism
    mass: 0.16084178877147576
    friction: 1.4274605253018815
  sensor_noise: 1.2770767258222797
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.2405278090855325
    onset: 0.5
    duration: 1.6565219076321906
    rise: 0.5169670336847478
    off_axis_deg: 1.8518876232497505
    tremor: 0.030430856407295002
  label: front
  faults: []
- name: triangular_prism-front-14
  object:
    shape: triangular_prism
    mass: 0.41870428888575634
    friction: 0.9086900643724722
  sensor_noise: 1.3187557170177877
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.5963213644143646
    onset: 0.5
    duration: 1.4142351369182808
    rise: 0.22678520625336948
    off_axis_deg: 12.4706271431561
    tremor: 0.023116669075643408
  label: front
  faults: []
- name: triangular_prism-front-15
  object:
    shape: triangular_prism
    mass: 0.21189645270285168
    friction: 0.9225705839041416
  sensor_noise: 0.8580475913854066
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.579843710841638
    onset: 0.5
    duration: 1.6071883364078605
    rise: 0.39457384113394844
    off_axis_deg: 13.743970524049923
    tremor: 0.07157241837258072
  label: front
  faults: []
- name: triangular_prism-up-0
  object:
    shape: triangular_prism
    mass: 0.3839314039326777
    friction: 1.1321446752901878
  sensor_noise: 1.8818030501583591
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.477941133767319
    onset: 0.5
    duration: 2.087554161968414
    rise: 0.7908665906643921
    off_axis_deg: 2.4184235156141787
    tremor: 0.07784397479146034
  label: up
  faults: []
- name: triangular_prism-up-1
  object:
    shape: triangular_prism
    mass: 0.18557549397941103
    friction: 0.7965348807178577
  sensor_noise: 1.0134628671720614
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.234041620159443
    onset: 0.5
    duration: 2.0885356315651533
    rise: 0.7715300075505913
    off_axis_deg: 4.673782363060807
    tremor: 0.025129690606155882
  label: up
  faults: []
- name: triangular_prism-up-2
  object:
    shape: triangular_prism
    mass: 0.18923987986685553
    friction: 0.6057242158281272
  sensor_noise: 1.8408732468889322
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.2725716826697733
    onset: 0.5
    duration: 1.493184997949958
    rise: 0.2917758047890644
    off_axis_deg: 10.316935009519874
    tremor: 0.015455839215890563
  label: up
  faults: []
- name: triangular_prism-up-3
  object:
    shape: triangular_prism
    mass: 0.23506639539048924
    friction: 0.8086510666017291
  sensor_noise: 1.1506231050825093
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.8135700138055153
    onset: 0.5
    duration: 1.4238017705150365
    rise: 0.23275433286173733
    off_axis_deg: 4.217192751357903
    tremor: 0.06771870716857042
  label: up
  faults: []
- name: triangular_prism-up-4
  object:
    shape: triangular_prism
    mass: 0.3324090740966796
    friction: 1.4486678831519177
  sensor_noise: 1.8969457605172457
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.2818204945325222
    onset: 0.5
    duration: 1.9603658740439975
    rise: 0.7066053650941657
    off_axis_deg: 18.432022619172855
    tremor: 0.05003030484137625
  label: up
  faults: []
- name: triangular_prism-up-5
  object:
    shape: triangular_prism
    mass: 0.3850776012088583
    friction: 1.025563896129038
  sensor_noise: 1.9465837443238658
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.9579562199734943
    onset: 0.5
    duration: 1.8886998154427346
    rise: 0.6472930635763353
    off_axis_deg: 18.444919438862154
    tremor: 0.06064404590991184
  label: up
  faults: []
- name: triangular_prism-up-6
  object:
    shape: triangular_prism
    mass: 0.4274846094838554
    friction: 0.6330039281316128
  sensor_noise: 0.8992466190371082
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.9959562576348535
    onset: 0.5
    duration: 1.3133605917103677
    rise: 0.4887864235992989
    off_axis_deg: 17.72878954082466
    tremor: 0.04625641132979773
  label: up
  faults: []
- name: triangular_prism-up-7
  object:
    shape: triangular_prism
    mass: 0.07308276402855782
    friction: 0.6063180859134799
  sensor_noise: 1.7552787675511823
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.296006904476667
    onset: 0.5
    duration: 1.5480857911361408
    rise: 0.6065291845455794
    off_axis_deg: 11.251754153322672
    tremor: 0.007616781323329232
  label: up
  faults: []
- name: triangular_prism-up-8
  object:
    shape: triangular_prism
    mass: 0.2127408312887072
    friction: 1.3723918859467985
  sensor_noise: 0.8696144430486473
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.8291406566110675
    onset: 0.5
    duration: 1.6404040459427665
    rise: 0.2217292347671682
    off_axis_deg: 16.108934698529406
    tremor: 0.00022141795087492257
  label: up
  faults: []
- name: triangular_prism-up-9
  object:
    shape: triangular_prism
    mass: 0.122010565343254
    friction: 1.4481329579519224
  sensor_noise: 0.5618137233073367
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.497276805857406
    onset: 0.5
    duration: 1.9492993477924532
    rise: 0.6657318610835579
    off_axis_deg: 5.876959664921088
    tremor: 0.001084622424373789
  label: up
  faults: []
- name: triangular_prism-up-10
  object:
    shape: triangular_prism
    mass: 0.09301954778756436
    friction: 0.6291821468388925
  sensor_noise: 1.6719883672627072
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.5347835757948207
    onset: 0.5
    duration: 1.3412905440788112
    rise: 0.3028270824371907
    off_axis_deg: 10.001048553641636
    tremor: 0.04451135925977723
  label: up
  faults: []
- name: triangular_prism-up-11
  object:
    shape: triangular_prism
    mass: 0.3364281397847614
    friction: 0.6539973016902264
  sensor_noise: 1.6488732958067371
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.9770659968310613
    onset: 0.5
    duration: 2.0351659222334573
    rise: 0.58891619815842
    off_axis_deg: 0.3664756259750779
    tremor: 0.03861689956596228
  label: up
  faults: []
- name: triangular_prism-up-12
  object:
    shape: triangular_prism
    mass: 0.22308496906177827
    friction: 1.401128879142626
  sensor_noise: 0.5057422475830337
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.1018557013768464
    onset: 0.5
    duration: 1.679631095588491
    rise: 0.7394543819597814
    off_axis_deg: 16.110637161777397
    tremor: 0.05782025349183343
  label: up
  faults: []
- name: triangular_prism-up-13
  object:
    shape: triangular_prism
    mass: 0.48233880732998646
    friction: 0.7772852732829784
  sensor_noise: 1.4063363808112215
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.707056068339679
    onset: 0.5
    duration: 2.285699688045974
    rise: 0.7960590261160643
    off_axis_deg: 9.94145552453107
    tremor: 0.011922087601839841
  label: up
  faults: []
- name: triangular_prism-up-14
  object:
    shape: triangular_prism
    mass: 0.17597944095136508
    friction: 1.3882021612093465
  sensor_noise: 0.7956926776760134
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.669964075177463
    onset: 0.5
    duration: 1.4194265993095452
    rise: 0.4126772179720845
    off_axis_deg: 6.361754176840179
    tremor: 0.06954648576629763
  label: up
  faults: []
- name: triangular_prism-up-15
  object:
    shape: triangular_prism
    mass: 0.4894132748349495
    friction: 1.3774222478457796
  sensor_noise: 1.6552351343075926
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.8156252687066265
    onset: 0.5
    duration: 1.6432402786069036
    rise: 0.5373690902663624
    off_axis_deg: 9.755655390818497
    tremor: 0.07737104502849214
  label: up
  faults: []
- name: triangular_prism-down-0
  object:
    shape: triangular_prism
    mass: 0.39785890978532223
    friction: 1.270314546274527
  sensor_noise: 0.6948885163549973
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.163873221206622
    onset: 0.5
    duration: 1.6861589779009165
    rise: 0.2214529715142465
    off_axis_deg: 6.134842660715332
    tremor: 0.07711789168852534
  label: down
  faults: []
- name: triangular_prism-down-1
  object:
    shape: triangular_prism
    mass: 0.34687645892041546
    friction: 0.5339888457979503
  sensor_noise: 0.9849213015861313
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.1622778583016817
    onset: 0.5
    duration: 1.0401933862495882
    rise: 0.22803245035809808
    off_axis_deg: 18.71498303033389
    tremor: 0.06393644088117806
  label: down
  faults: []
- name: triangular_prism-down-2
  object:
    shape: triangular_prism
    mass: 0.19370001128245307
    friction: 1.069832294269618
  sensor_noise: 0.8225912934113342
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.4994593831474146
    onset: 0.5
    duration: 1.4540870363937535
    rise: 0.35438823722577356
    off_axis_deg: 16.645333771152938
    tremor: 0.038839167941391015
  label: down
  faults: []
- name: triangular_prism-down-3
  object:
    shape: triangular_prism
    mass: 0.2863069292354589
    friction: 0.5348514283955516
  sensor_noise: 1.7019702855079117
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.7911400486634745
    onset: 0.5
    duration: 1.6787679011276813
    rise: 0.5120628337035333
    off_axis_deg: 8.324346388403681
    tremor: 0.049012444701642094
  label: down
  faults: []
- name: triangular_prism-down-4
  object:
    shape: triangular_prism
    mass: 0.49283207415998903
    friction: 0.7278188723255506
  sensor_noise: 0.9579067973565603
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.7022094971182606
    onset: 0.5
    duration: 1.569077511406387
    rise: 0.47794411822430044
    off_axis_deg: 10.648017818294663
    tremor: 0.0029268802162143626
  label: down
  faults: []
- name: triangular_prism-down-5
  object:
    shape: triangular_prism
    mass: 0.26229642572109985
    friction: 0.9077061434288367
  sensor_noise: 0.9152907165357959
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.6047464645002516
    onset: 0.5
    duration: 1.6417044975551085
    rise: 0.7760061251849468
    off_axis_deg: 9.738352920917624
    tremor: 0.06271333785857532
  label: down
  faults: []
- name: triangular_prism-down-6
  object:
    shape: triangular_prism
    mass: 0.2684975724092686
    friction: 0.8420300653242322
  sensor_noise: 1.7828362207316446
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.0066666483181166
    onset: 0.5
    duration: 1.8155593002389954
    rise: 0.401131021170842
    off_axis_deg: 12.875962998751579
    tremor: 0.05421471039071463
  label: down
  faults: []
- name: triangular_prism-down-7
  object:
    shape: triangular_prism
    mass: 0.2422137288147761
    friction: 0.8435358569976847
  sensor_noise: 1.8292397236399591
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.4645410697418115
    onset: 0.5
    duration: 2.0604764909805535
    rise: 0.579007439409134
    off_axis_deg: 9.513605842442539
    tremor: 0.01650337859805476
  label: down
  faults: []
- name: triangular_prism-down-8
  object:
    shape: triangular_prism
    mass: 0.43840056634337815
    friction: 1.025678107056787
  sensor_noise: 0.5570394271275303
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.813618391426022
    onset: 0.5
    duration: 1.5701748328893252
    rise: 0.32673976432992724
    off_axis_deg: 5.283094938445558
    tremor: 0.060687991765734424
  label: down
  faults: []
- name: triangular_prism-down-9
  object:
    shape: triangular_prism
    mass: 0.22333842350773453
    friction: 1.442136984132929
  sensor_noise: 1.0718806303654262
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.455120064827491
    onset: 0.5
    duration: 1.4162785726908758
    rise: 0.42198800216418264
    off_axis_deg: 0.948798255395793
    tremor: 0.0564570261475903
  label: down
  faults: []
- name: triangular_prism-down-10
  object:
    shape: triangular_prism
    mass: 0.21338954176110925
    friction: 0.9521993859434245
  sensor_noise: 1.1873467173477499
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.7470848124549025
    onset: 0.5
    duration: 1.606743118144281
    rise: 0.7334793920806413
    off_axis_deg: 4.644014717320477
    tremor: 0.040307072805576896
  label: down
  faults: []
- name: triangular_prism-down-11
  object:
    shape: triangular_prism
    mass: 0.38177609581556793
    friction: 1.3881289013340825
  sensor_noise: 0.7862184461064685
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.5995943417465894
    onset: 0.5
    duration: 1.1400032828775222
    rise: 0.30346338181872595
    off_axis_deg: 15.990883452292248
    tremor: 0.07317360268125445
  label: down
  faults: []
- name: triangular_prism-down-12
  object:
    shape: triangular_prism
    mass: 0.26932539759674023
    friction: 0.7827776184931883
  sensor_noise: 0.7437130518956716
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.7058357875931103
    onset: 0.5
    duration: 1.674184257360018
    rise: 0.5228084135402953
    off_axis_deg: 15.585499722888429
    tremor: 0.004178978354835943
  label: down
  faults: []
- name: triangular_prism-down-13
  object:
    shape: triangular_prism
    mass: 0.3720724206204124
    friction: 1.0337820020341693
  sensor_noise: 1.022228259550647
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.7315741703000316
    onset: 0.5
    duration: 1.9658189484851905
    rise: 0.7284875553548451
    off_axis_deg: 16.60376433564789
    tremor: 0.07646125636699229
  label: down
  faults: []
- name: triangular_prism-down-14
  object:
    shape: triangular_prism
    mass: 0.4307915613657161
    friction: 1.1705533402505144
  sensor_noise: 1.312409408940867
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.88962191565455
    onset: 0.5
    duration: 1.58573907884597
    rise: 0.779159089660175
    off_axis_deg: 13.11703832905312
    tremor: 0.017377819884264564
  label: down
  faults: []
- name: triangular_prism-down-15
  object:
    shape: triangular_prism
    mass: 0.10559152183496631
    friction: 0.6001097902334188
  sensor_noise: 1.9650812204437933
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.754585738437832
    onset: 0.5
    duration: 1.9286992483117533
    rise: 0.5746488535248689
    off_axis_deg: 2.6755205343748023
    tremor: 0.0640963668810932
  label: down
  faults: []
- name: triangular_prism-joint_grasp-0
  object:
    shape: triangular_prism
    mass: 0.2563350617377551
    friction: 0.7031163739000909
  sensor_noise: 0.6016700150904606
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1667665480164699
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.030257958661602684
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-1
  object:
    shape: triangular_prism
    mass: 0.1088203731562484
    friction: 1.0100429264988156
  sensor_noise: 0.631268667928831
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3222300165525558
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0964069490749481
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-2
  object:
    shape: triangular_prism
    mass: 0.37436025311290355
    friction: 0.5040475783922536
  sensor_noise: 1.858667829801976
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.33709774073980747
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04294378035481678
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-3
  object:
    shape: triangular_prism
    mass: 0.49664632559675964
    friction: 0.609918397342987
  sensor_noise: 1.90697541764494
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4964030390580043
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04660059183349877
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-4
  object:
    shape: triangular_prism
    mass: 0.1424459565666694
    friction: 1.4807764611843555
  sensor_noise: 1.7931030703893085
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.15157677584190168
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.040714361984362346
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-5
  object:
    shape: triangular_prism
    mass: 0.4107546446017485
    friction: 1.3407001120933408
  sensor_noise: 1.1259582725417976
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.46037772032224444
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08200104181798427
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-6
  object:
    shape: triangular_prism
    mass: 0.2938079435539746
    friction: 1.16603036572191
  sensor_noise: 1.3531643843769765
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.28295546400584226
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.021627348819764657
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-7
  object:
    shape: triangular_prism
    mass: 0.4863389024247243
    friction: 1.2022951530810722
  sensor_noise: 1.7036766744984888
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4778358324357195
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.02459323101818763
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-8
  object:
    shape: triangular_prism
    mass: 0.2583304105622861
    friction: 0.8460113089681349
  sensor_noise: 0.5857261665624454
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.33981118928045007
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07018105531857134
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-9
  object:
    shape: triangular_prism
    mass: 0.49939119630033174
    friction: 0.6750402394479593
  sensor_noise: 1.1462202438378415
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2853234595220355
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05462283304165251
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-10
  object:
    shape: triangular_prism
    mass: 0.14714679621148197
    friction: 0.6363069544120494
  sensor_noise: 1.3077087858368195
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3516649073499476
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04276460221319261
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-11
  object:
    shape: triangular_prism
    mass: 0.3136535228681151
    friction: 1.2796785186451842
  sensor_noise: 1.4984892347773737
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2760057287854936
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.020154229308726714
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-12
  object:
    shape: triangular_prism
    mass: 0.3403783974163651
    friction: 1.4432558251835936
  sensor_noise: 1.8084171466866137
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.43735712521484604
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05111165592047785
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-13
  object:
    shape: triangular_prism
    mass: 0.17352748231326054
    friction: 0.5371414735024342
  sensor_noise: 0.7728029593349242
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.28536002826188944
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08993811452287447
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-14
  object:
    shape: triangular_prism
    mass: 0.2649715434239371
    friction: 1.0762571068700937
  sensor_noise: 1.0334575423736647
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.16525680626793893
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08683032961696671
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-15
  object:
    shape: triangular_prism
    mass: 0.07182062885768695
    friction: 1.1959373196455316
  sensor_noise: 1.8299010409572838
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.39178162378032844
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.055811053132374805
  label: joint_grasp
  faults: []
- name: triangular_prism-twist-0
  object:
    shape: triangular_prism
    mass: 0.13665250805311296
    friction: 0.6593699005994634
  sensor_noise: 0.7365081204250061
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.0393404294704567
    onset: 0.5
    duration: 1.265962592764152
    rise: 0.5049701693342579
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-1
  object:
    shape: triangular_prism
    mass: 0.4544161304451135
    friction: 0.9942083518986301
  sensor_noise: 0.9795016854461311
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.016259074481044668
    onset: 0.5
    duration: 1.1705858419937485
    rise: 0.27661899600272477
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-2
  object:
    shape: triangular_prism
    mass: 0.2482070524796226
    friction: 0.6394568234562117
  sensor_noise: 1.705749783407299
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.019489547473010495
    onset: 0.5
    duration: 1.313198988133758
    rise: 0.26675515954471013
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-3
  object:
    shape: triangular_prism
    mass: 0.42302333752907895
    friction: 1.0645241313409917
  sensor_noise: 1.7238869029523478
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.024477539483367127
    onset: 0.5
    duration: 0.9780481844260209
    rise: 0.37320942007305813
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-4
  object:
    shape: triangular_prism
    mass: 0.24821736271761058
    friction: 1.416352207893791
  sensor_noise: 1.5940636723018986
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.02378753477181634
    onset: 0.5
    duration: 1.4692709601900136
    rise: 0.5938982369787797
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-5
  object:
    shape: triangular_prism
    mass: 0.31116537021727125
    friction: 0.9871806459212885
  sensor_noise: 1.5798144221415742
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.01639516664916209
    onset: 0.5
    duration: 1.16396750526445
    rise: 0.528377969829519
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-6
  object:
    shape: triangular_prism
    mass: 0.4390284843897209
    friction: 1.2227855447771216
  sensor_noise: 1.3157944624047135
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.025638397908013172
    onset: 0.5
    duration: 1.1785633992858648
    rise: 0.3504655168955924
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-7
  object:
    shape: triangular_prism
    mass: 0.4348816415383737
    friction: 1.4490054168584936
  sensor_noise: 0.5044805702107404
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.013555911504562358
    onset: 0.5
    duration: 1.6725790034206756
    rise: 0.5250597333710002
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-8
  object:
    shape: triangular_prism
    mass: 0.10793788900938003
    friction: 1.0486739798296558
  sensor_noise: 0.6542839594293137
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.03941321990780209
    onset: 0.5
    duration: 1.666671983817977
    rise: 0.4674986740249396
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-9
  object:
    shape: triangular_prism
    mass: 0.18059865216059529
    friction: 0.748550333037589
  sensor_noise: 0.5283010420953902
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.02237726440914471
    onset: 0.5
    duration: 1.2052041992130413
    rise: 0.2475192321258534
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-10
  object:
    shape: triangular_prism
    mass: 0.280435827481325
    friction: 0.6333526213806593
  sensor_noise: 1.719634222850313
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.028492861921012268
    onset: 0.5
    duration: 1.1565324864076219
    rise: 0.4315614586511011
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-11
  object:
    shape: triangular_prism
    mass: 0.09925256808054822
    friction: 1.467423227907127
  sensor_noise: 0.5919909729419222
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.02445033598457653
    onset: 0.5
    duration: 1.3719542982122457
    rise: 0.5208735471902124
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-12
  object:
    shape: triangular_prism
    mass: 0.10929911528755729
    friction: 0.5544356317567858
  sensor_noise: 0.7465722104495678
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.025716550287229745
    onset: 0.5
    duration: 1.572143488577928
    rise: 0.4081213775510052
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-13
  object:
    shape: triangular_prism
    mass: 0.07428134147150792
    friction: 0.6406489635237318
  sensor_noise: 1.7340717832667232
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.010830323231465492
    onset: 0.5
    duration: 1.2677546423436228
    rise: 0.5333073913020028
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-14
  object:
    shape: triangular_prism
    mass: 0.28555099805257544
    friction: 1.302144450858119
  sensor_noise: 1.46127466596662
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.025033242610573624
    onset: 0.5
    duration: 1.2118038427954565
    rise: 0.35311231966699325
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-15
  object:
    shape: triangular_prism
    mass: 0.44515924109485494
    friction: 0.7962190419139202
  sensor_noise: 1.8807815700513377
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.017983664450308457
    onset: 0.5
    duration: 1.223325446072081
    rise: 0.5061158522912574
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-bump-0
  object:
    shape: triangular_prism
    mass: 0.3171849788912472
    friction: 1.3835351193732914
  sensor_noise: 1.2378412307631572
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 4.35671897770933
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-1
  object:
    shape: triangular_prism
    mass: 0.4710655493638288
    friction: 0.8014529140093539
  sensor_noise: 1.315231055112919
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 7.328235199079577
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-2
  object:
    shape: triangular_prism
    mass: 0.2150394878660194
    friction: 1.394794217398902
  sensor_noise: 0.9866632738243621
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 5.555995428906824
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-3
  object:
    shape: triangular_prism
    mass: 0.06471462427995606
    friction: 0.5257822896473876
  sensor_noise: 0.9621867581044
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 9.178038038353048
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-4
  object:
    shape: triangular_prism
    mass: 0.43621704182636856
    friction: 0.8608982178525943
  sensor_noise: 1.7249084613765437
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 7.5637305765702365
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-5
  object:
    shape: triangular_prism
    mass: 0.36478050144194085
    friction: 1.4486833575860303
  sensor_noise: 1.5270083725358377
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 9.477027530570346
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-6
  object:
    shape: triangular_prism
    mass: 0.13368319357850778
    friction: 0.9976249429831198
  sensor_noise: 0.5279953137815672
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 5.079521356364483
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-7
  object:
    shape: triangular_prism
    mass: 0.10046101164557619
    friction: 1.0941335521643447
  sensor_noise: 1.1458971222740582
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 4.129467134366037
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-8
  object:
    shape: triangular_prism
    mass: 0.32220003861930624
    friction: 0.5182496825440395
  sensor_noise: 1.6511241867939765
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 8.460242808715272
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-9
  object:
    shape: triangular_prism
    mass: 0.1727579760397595
    friction: 1.3760723717814278
  sensor_noise: 0.7105465516353016
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 3.147327664806946
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-10
  object:
    shape: triangular_prism
    mass: 0.18784002872604683
    friction: 0.7722216176657505
  sensor_noise: 1.6249908740734653
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 4.477839535410936
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-11
  object:
    shape: triangular_prism
    mass: 0.45866113186311863
    friction: 0.8817286946813198
  sensor_noise: 1.1744551821108775
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 6.877021579442874
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-12
  object:
    shape: triangular_prism
    mass: 0.4255631103909932
    friction: 1.4999797690908114
  sensor_noise: 1.145255645765577
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 7.246946219237821
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-13
  object:
    shape: triangular_prism
    mass: 0.2244834756171702
    friction: 1.0306894864949896
  sensor_noise: 1.4818130428043512
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 3.517509483123771
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-14
  object:
    shape: triangular_prism
    mass: 0.08532367202735616
    friction: 0.777752226938349
  sensor_noise: 1.9102555840638018
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 3.2956239102868823
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-15
  object:
    shape: triangular_prism
    mass: 0.2400895190646113
    friction: 0.6342458167421595
  sensor_noise: 1.6366833946198414
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 3.0196997068209748
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-insist-0
  object:
    shape: triangular_prism
    mass: 0.3809781978622486
    friction: 0.8446819087201207
  sensor_noise: 0.6100106555568744
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.967261870791091
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 18.50719474927149
    tremor: 0.05566643838464981
    rate: 3.261127131023838
  label: back
  faults: []
- name: triangular_prism-insist-1
  object:
    shape: triangular_prism
    mass: 0.06060571546918253
    friction: 0.7700405231911278
  sensor_noise: 0.56458632719753
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.827059366631978
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 6.346489787463572
    tremor: 0.029249840998192226
    rate: 2.2700436756187585
  label: back
  faults: []
- name: triangular_prism-insist-2
  object:
    shape: triangular_prism
    mass: 0.3908950022298161
    friction: 1.0874714332513402
  sensor_noise: 1.9370205336594835
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.400911334090079
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.3280819956726795
    tremor: 0.046020761191013955
    rate: 8.010859028450879
  label: back
  faults: []
- name: triangular_prism-insist-3
  object:
    shape: triangular_prism
    mass: 0.12499469668096906
    friction: 1.2116406252131968
  sensor_noise: 1.645362648493471
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.0062067985025696
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 12.226245115715555
    tremor: 0.025151024652661932
    rate: 9.80854641492478
  label: back
  faults: []
- name: triangular_prism-insist-4
  object:
    shape: triangular_prism
    mass: 0.3495730851101592
    friction: 1.1336984507625516
  sensor_noise: 1.0592437618861423
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.754735949716066
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 3.025041047329915
    tremor: 0.0792106576301198
    rate: 5.881919922755556
  label: back
  faults: []
- name: triangular_prism-insist-5
  object:
    shape: triangular_prism
    mass: 0.38379386341842187
    friction: 1.0173811452198016
  sensor_noise: 1.3387304428642326
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.593430824716673
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.842616573660159
    tremor: 0.06724200623958322
    rate: 8.075653277643104
  label: back
  faults: []
- name: triangular_prism-insist-6
  object:
    shape: triangular_prism
    mass: 0.36135462259465534
    friction: 1.0816507553447212
  sensor_noise: 1.5900765112753967
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.223388960044057
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.8459816874175674
    tremor: 0.05982639276529746
    rate: 8.54244151136706
  label: back
  faults: []
- name: triangular_prism-insist-7
  object:
    shape: triangular_prism
    mass: 0.4311548480648049
    friction: 0.6351199913141484
  sensor_noise: 1.3081291301273263
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.492752950470431
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 9.10461894893502
    tremor: 0.03432246082522841
    rate: 3.4641117771819188
  label: back
  faults: []
- name: triangular_prism-insist-8
  object:
    shape: triangular_prism
    mass: 0.4452846496188312
    friction: 1.2919030750525144
  sensor_noise: 1.6391728916890391
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.879732301087147
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 6.291573158842487
    tremor: 0.04889015591602083
    rate: 8.502467355309562
  label: back
  faults: []
- name: triangular_prism-insist-9
  object:
    shape: triangular_prism
    mass: 0.38217853467675655
    friction: 0.7708794017125346
  sensor_noise: 1.559235194938604
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 5.037322275925502
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 18.181852727552407
    tremor: 0.004200516711040248
    rate: 2.1970117278760704
  label: back
  faults: []
- name: triangular_prism-insist-10
  object:
    shape: triangular_prism
    mass: 0.34074411912748653
    friction: 0.9182394466301501
  sensor_noise: 1.7249628769257557
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.473124216085795
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 18.876992042762634
    tremor: 0.07121537848959049
    rate: 5.191423845269561
  label: back
  faults: []
- name: triangular_prism-insist-11
  object:
    shape: triangular_prism
    mass: 0.126508116503134
    friction: 0.8630730000340452
  sensor_noise: 1.2851000071765208
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.243496264134979
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 1.775189956030614
    tremor: 0.030316269321562565
    rate: 7.719781065342894
  label: back
  faults: []
- name: triangular_prism-insist-12
  object:
    shape: triangular_prism
    mass: 0.31389063224524716
    friction: 1.239904904696493
  sensor_noise: 1.4637498641308824
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.29443102853946
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 2.601271082762777
    tremor: 0.07576650430055906
    rate: 3.247104483764377
  label: back
  faults: []
- name: triangular_prism-insist-13
  object:
    shape: triangular_prism
    mass: 0.19486910454672868
    friction: 0.7667792033700399
  sensor_noise: 1.7017887920263894
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.300994596884625
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 4.805840266101102
    tremor: 0.01902952585722617
    rate: 5.125572207266354
  label: back
  faults: []
- name: triangular_prism-insist-14
  object:
    shape: triangular_prism
    mass: 0.45770498695764605
    friction: 0.5550501003062785
  sensor_noise: 1.5526596970999949
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.0369535379370785
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 6.846583560118161
    tremor: 0.07835207978473432
    rate: 5.197362501886908
  label: back
  faults: []
- name: triangular_prism-insist-15
  object:
    shape: triangular_prism
    mass: 0.31201474997969986
    friction: 0.7389161296624572
  sensor_noise: 0.7682093790646958
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.418002906936563
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 10.868487787645488
    tremor: 0.009462324257676099
    rate: 2.699409645715007
  label: back
  faults: []
- name: triangular_prism-approach-0
  object:
    shape: triangular_prism
    mass: 0.34575727886979735
    friction: 1.4357302090636561
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8189622103442102
    displacement:
    - 0.27061438573783947
    - -0.05894858625741449
    - 0.2192257272766351
    turn_deg:
    - 2.4587591831130444
    - 18.429402969660284
    - -56.84686286741287
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.35935504289851
    onset: 1.968644021335119
    duration: 1.9797623687582084
    rise: 0.6336656883086498
    off_axis_deg: 17.759919728710138
    tremor: 0.03216201710165449
  label: approach
  faults: []
- name: triangular_prism-approach-1
  object:
    shape: triangular_prism
    mass: 0.24337280603099165
    friction: 1.4062118831358061
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.780683907315341
    displacement:
    - -0.24169682317068378
    - -0.054363815834109576
    - 0.2287644085289053
    turn_deg:
    - 22.136226827790658
    - -6.800591784204249
    - 77.20412772996949
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.8487541483475947
    duration: 1.2064495545819516
    rise: 0.3026465777860313
    off_axis_deg: 0.3710157796154623
    tremor: 0.07302581891184945
  label: approach
  faults: []
- name: triangular_prism-approach-2
  object:
    shape: triangular_prism
    mass: 0.41660284603006625
    friction: 0.5608498108079253
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0162281364321257
    displacement:
    - 0.1613841211202247
    - -0.09342779420401738
    - 0.2939497211308198
    turn_deg:
    - -8.116392074828566
    - 2.744810115334156
    - 42.93319475397996
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.425029358806601
    onset: 1.7582143560183325
    duration: 1.455529936136375
    rise: 0.5216505268279217
    off_axis_deg: 12.14399239569058
    tremor: 0.07520419603190619
  label: approach
  faults: []
- name: triangular_prism-approach-3
  object:
    shape: triangular_prism
    mass: 0.12810388656601948
    friction: 0.5790305039374586
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9842104409720335
    displacement:
    - 0.12638346007372522
    - -0.4949537710780956
    - -0.08785119747367423
    turn_deg:
    - -6.454906280613612
    - -1.304062293025824
    - -23.696223646566864
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.4489830812577886
    onset: 1.7057686886649477
    duration: 2.154673228225789
    rise: 0.7684319779956752
    off_axis_deg: 1.4331258913050227
    tremor: 0.001659755473145319
  label: approach
  faults: []
- name: triangular_prism-approach-4
  object:
    shape: triangular_prism
    mass: 0.4750963569365393
    friction: 1.2903390387072418
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2381432038416604
    displacement:
    - 0.4396178025006223
    - -0.17527804911282827
    - 0.31393512746468566
    turn_deg:
    - 0.09150366810033454
    - -5.661329460916683
    - 34.574314064459585
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.319434412931669
    onset: 2.671722776162565
    duration: 2.0408559565346374
    rise: 0.5545626120251723
    off_axis_deg: 14.342053474928937
    tremor: 0.07781966164159092
  label: approach
  faults: []
- name: triangular_prism-approach-5
  object:
    shape: triangular_prism
    mass: 0.09469311530964701
    friction: 1.3954720553659514
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0165046097741681
    displacement:
    - -0.3536934043050789
    - 0.20102343425493654
    - 0.31647028344685046
    turn_deg:
    - -2.7734600278174804
    - 1.8053872160813944
    - 40.50797371816125
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.2602588270549795
    onset: 2.113735148515261
    duration: 1.9073794059733022
    rise: 0.6157512784250007
    off_axis_deg: 8.76741767834374
    tremor: 0.05676308164103396
  label: approach
  faults: []
- name: triangular_prism-approach-6
  object:
    shape: triangular_prism
    mass: 0.386259934596348
    friction: 0.8417099671706736
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2804291900122884
    displacement:
    - 0.4038681194041113
    - 0.14419599567977798
    - -0.31139604726495
    turn_deg:
    - 2.7194400563423784
    - 21.263590123118323
    - -1.5909740519172146
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.8755186582368752
    duration: 1.602631952148815
    rise: 0.6011201530843394
    off_axis_deg: 16.438824964516524
    tremor: 0.014948806205002345
  label: approach
  faults: []
- name: triangular_prism-approach-7
  object:
    shape: triangular_prism
    mass: 0.12286990344734705
    friction: 0.6765538156555071
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.627433923985169
    displacement:
    - 0.0025056874690711525
    - 0.11227474434559216
    - -0.21597145053276112
    turn_deg:
    - -1.1040816796012032
    - -11.60222278814478
    - -76.61718976309349
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.167463376684362
    onset: 1.5664263200317237
    duration: 1.6392299264169916
    rise: 0.45723467194546047
    off_axis_deg: 9.708913116985698
    tremor: 0.005581428688526069
  label: approach
  faults: []
- name: triangular_prism-approach-8
  object:
    shape: triangular_prism
    mass: 0.3824694250284047
    friction: 0.8820684887983857
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0667595096419453
    displacement:
    - -0.13303492732329675
    - -0.33199896653811606
    - -0.3679226018314105
    turn_deg:
    - 7.177100789095837
    - 10.356753405576587
    - -27.81882165713408
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.866718813760372
    onset: 2.3550773254121378
    duration: 1.5973541515253677
    rise: 0.2979362040268912
    off_axis_deg: 11.58078357301067
    tremor: 0.015528562742021973
  label: approach
  faults: []
- name: triangular_prism-approach-9
  object:
    shape: triangular_prism
    mass: 0.32805585063569037
    friction: 1.279343527471628
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0737179631235059
    displacement:
    - -0.4809670059879137
    - 0.08795841929103672
    - -0.019406674014044376
    turn_deg:
    - -25.326889178854653
    - 1.9326515840016119
    - -18.12269380538548
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.143445964194855
    onset: 1.8028763354695814
    duration: 1.8728365582232602
    rise: 0.6015230774323619
    off_axis_deg: 17.558599590029054
    tremor: 0.024744125424230035
  label: approach
  faults: []
- name: triangular_prism-approach-10
  object:
    shape: triangular_prism
    mass: 0.07336597466614624
    friction: 0.8948270040768961
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0645846054070107
    displacement:
    - -0.5260166711078427
    - 0.2463429263817026
    - -0.030684712578196
    turn_deg:
    - -11.643676721144342
    - 3.559195600706141
    - 63.090759201773494
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.999294062950722
    onset: 2.0864184335690084
    duration: 1.7352379309193133
    rise: 0.3412265295604984
    off_axis_deg: 2.530114235949237
    tremor: 0.07544111327172826
  label: approach
  faults: []
- name: triangular_prism-approach-11
  object:
    shape: triangular_prism
    mass: 0.13743652685968627
    friction: 0.5313987058779679
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9850950412035133
    displacement:
    - 0.30871989020499047
    - 0.27589052031739925
    - 0.12179478680870985
    turn_deg:
    - -14.316697408861987
    - 23.845482829078552
    - -64.49289656920821
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.494202016369686
    onset: 1.5896906181360488
    duration: 1.4955220219725567
    rise: 0.2971828666510376
    off_axis_deg: 12.075131981767795
    tremor: 0.06545719518393048
  label: approach
  faults: []
- name: triangular_prism-approach-12
  object:
    shape: triangular_prism
    mass: 0.4018168170787012
    friction: 0.6292418799330923
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0288204030882
    displacement:
    - -0.2765252390069624
    - -0.39628750213065994
    - -0.1929133569645523
    turn_deg:
    - 14.421927307669515
    - -4.307030319016348
    - 75.05206420928553
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.6615208940813715
    onset: 2.2657710731973593
    duration: 2.0132248577569314
    rise: 0.7488729521199549
    off_axis_deg: 1.5508523576706779
    tremor: 0.014637916482558895
  label: approach
  faults: []
- name: triangular_prism-approach-13
  object:
    shape: triangular_prism
    mass: 0.21420167893153924
    friction: 0.6773117625634114
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8505481276719853
    displacement:
    - -0.05390561142621447
    - -0.03160533690644029
    - 0.3092692484514069
    turn_deg:
    - -0.3508367698764447
    - 0.6229720157059542
    - 29.9008311578755
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.8565864572867294
    onset: 1.6821671129348301
    duration: 1.5946100347682712
    rise: 0.7913923158740443
    off_axis_deg: 5.928249997353405
    tremor: 0.04015499066009582
  label: approach
  faults: []
- name: triangular_prism-approach-14
  object:
    shape: triangular_prism
    mass: 0.1778971311203622
    friction: 1.2299166198171427
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.6250798592429968
    displacement:
    - 0.22403283394567164
    - 0.06239482334438067
    - 0.0731735885108107
    turn_deg:
    - 6.712315288486353
    - 4.178175393895876
    - -68.36195438993727
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.646834247032917
    onset: 2.10044273572175
    duration: 1.3848636052145475
    rise: 0.36597321253068404
    off_axis_deg: 10.883707448402477
    tremor: 0.036652923057235956
  label: approach
  faults: []
- name: triangular_prism-approach-15
  object:
    shape: triangular_prism
    mass: 0.37192141200022133
    friction: 1.3690633670284558
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7500779829447921
    displacement:
    - 0.21103049529303572
    - -0.030007498017564662
    - -0.09160675067056254
    turn_deg:
    - 0.5605742866804819
    - 25.201661502309516
    - -22.924924965063383
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.6516699384425815
    duration: 1.7100987720468994
    rise: 0.48449901255361044
    off_axis_deg: 12.034095174296288
    tremor: 0.047800070867562765
  label: approach
  faults: []
- name: triangular_prism-sequence-front-up
  object:
    shape: triangular_prism
    mass: 0.28179202210055354
    friction: 1.3309727699988776
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.168296125369463
    onset: 0.5
    duration: 1.5131441229098184
    rise: 0.6456051060767263
    off_axis_deg: 18.35524865792289
    tremor: 0.050560815357604816
  - kind: pull
    direction: up
    magnitude: 1.4336135477111758
    onset: 2.8131441229098186
    duration: 1.4187860392245026
    rise: 0.5343932301655474
    off_axis_deg: 8.786842638792823
    tremor: 0.07109484875063833
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.031930162134321
    duration: 1.6045973254401003
    rise: 0.24072275720742659
    off_axis_deg: 4.353757690653584
    tremor: 0.06598177697616628
  label: sequence
  faults: []
- name: triangular_prism-sequence-front-down
  object:
    shape: triangular_prism
    mass: 0.4117506543740008
    friction: 0.7473937934296513
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.1281493127530635
    onset: 0.5
    duration: 1.6067315029839773
    rise: 0.5346364409181659
    off_axis_deg: 10.108019346091542
    tremor: 0.017661501159821118
  - kind: pull
    direction: down
    magnitude: 1.8349432548227864
    onset: 2.906731502983977
    duration: 2.075183274687326
    rise: 0.6478230587015519
    off_axis_deg: 11.028169850693246
    tremor: 0.00833712317766846
  - kind: pull
    direction: back
    magnitude: 3.4166703615770624
    onset: 5.781914777671303
    duration: 1.8258897631445907
    rise: 0.3290179828085353
    off_axis_deg: 12.81167020281769
    tremor: 0.0458610449968223
  label: sequence
  faults: []
- name: triangular_prism-sequence-front-twist
  object:
    shape: triangular_prism
    mass: 0.28534449717191596
    friction: 0.5554175892237743
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.3796697942213187
    onset: 0.5
    duration: 2.0118922159750925
    rise: 0.5704692487802274
    off_axis_deg: 5.716803631099894
    tremor: 0.017727399547120628
  - kind: torque
    axis: yaw
    magnitude: 0.03620497742696746
    onset: 3.3118922159750923
    duration: 1.1269206758324335
    rise: 0.3699087763985781
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.762906436839615
    onset: 5.238812891807526
    duration: 1.5719322875806296
    rise: 0.4660717157571635
    off_axis_deg: 8.15992056103495
    tremor: 0.05091647485367102
  label: sequence
  faults: []
- name: triangular_prism-sequence-front-bump
  object:
    shape: triangular_prism
    mass: 0.31063357901615307
    friction: 1.49655926018241
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.7863207521173843
    onset: 0.5
    duration: 1.8906614012621494
    rise: 0.6720879349460063
    off_axis_deg: 17.143642022850496
    tremor: 0.042308056925915376
  - kind: impulse
    direction: front
    magnitude: 7.996610830614165
    onset: 3.1906614012621493
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.0106614012621495
    duration: 1.8067607678733255
    rise: 0.35270993035873344
    off_axis_deg: 10.726962773194852
    tremor: 0.006061093815604171
  label: sequence
  faults: []
- name: triangular_prism-sequence-up-front
  object:
    shape: triangular_prism
    mass: 0.22265483917800627
    friction: 1.369684615226435
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.146209963849721
    onset: 0.5
    duration: 1.1725479487367796
    rise: 0.25004540668713876
    off_axis_deg: 13.004985848222855
    tremor: 0.027489034212237033
  - kind: pull
    direction: front
    magnitude: 3.608113726453026
    onset: 2.4725479487367794
    duration: 1.609923702794306
    rise: 0.7767960422967597
    off_axis_deg: 2.8225460690441184
    tremor: 0.06898799431123132
  - kind: pull
    direction: back
    magnitude: 3.0254574357193773
    onset: 4.882471651531085
    duration: 1.73038342687168
    rise: 0.48295683503750564
    off_axis_deg: 14.121261959201167
    tremor: 0.06702903790202275
  label: sequence
  faults: []
- name: triangular_prism-sequence-up-down
  object:
    shape: triangular_prism
    mass: 0.1500842935526996
    friction: 1.302384896367243
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.055172503737242
    onset: 0.5
    duration: 1.1773196891217887
    rise: 0.2463965844914009
    off_axis_deg: 16.96991714471871
    tremor: 0.04425517746630442
  - kind: pull
    direction: down
    magnitude: 1.158575132937242
    onset: 2.4773196891217886
    duration: 1.6289841634470896
    rise: 0.7340817189024957
    off_axis_deg: 15.456362034594715
    tremor: 0.06233220119038051
  - kind: pull
    direction: back
    magnitude: 4.9188282306605355
    onset: 4.906303852568878
    duration: 1.2827580217068915
    rise: 0.45357182022352616
    off_axis_deg: 7.324931591982193
    tremor: 0.007845385203875095
  label: sequence
  faults: []
- name: triangular_prism-sequence-up-twist
  object:
    shape: triangular_prism
    mass: 0.3599533158986448
    friction: 1.1293263724144988
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.113338865220893
    onset: 0.5
    duration: 1.645056982377234
    rise: 0.6800677274656829
    off_axis_deg: 3.4462408973652714
    tremor: 0.013846887458121505
  - kind: torque
    axis: yaw
    magnitude: 0.021097962391913944
    onset: 2.945056982377234
    duration: 1.3725413050080473
    rise: 0.4772616336411298
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.4357233981843653
    onset: 5.117598287385281
    duration: 2.119010264950032
    rise: 0.631887865439698
    off_axis_deg: 6.049681026622109
    tremor: 0.07127083330285865
  label: sequence
  faults: []
- name: triangular_prism-sequence-up-bump
  object:
    shape: triangular_prism
    mass: 0.38720766547509705
    friction: 0.7774372283472124
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.921838488115068
    onset: 0.5
    duration: 1.3998093432108858
    rise: 0.43041939118532724
    off_axis_deg: 12.546599449870024
    tremor: 0.02184936542297531
  - kind: impulse
    direction: left
    magnitude: 6.395418522751814
    onset: 2.6998093432108856
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.6684318341516144
    onset: 3.519809343210886
    duration: 1.8718932899611969
    rise: 0.6967106118812093
    off_axis_deg: 9.476245583597008
    tremor: 0.05703126565363586
  label: sequence
  faults: []
- name: triangular_prism-sequence-down-front
  object:
    shape: triangular_prism
    mass: 0.11029477081712036
    friction: 0.6392875340615978
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.013714912455664
    onset: 0.5
    duration: 1.225304837159014
    rise: 0.2426657739903986
    off_axis_deg: 10.868278143949457
    tremor: 0.03299235031105645
  - kind: pull
    direction: front
    magnitude: 4.713928532569858
    onset: 2.5253048371590143
    duration: 1.8455873154738152
    rise: 0.6141839938056227
    off_axis_deg: 13.575351292580091
    tremor: 0.01655781423002117
  - kind: pull
    direction: back
    magnitude: 4.020142714668882
    onset: 5.170892152632829
    duration: 1.7796725756281675
    rise: 0.7710256085516904
    off_axis_deg: 10.362363198128147
    tremor: 0.008916486780576261
  label: sequence
  faults: []
- name: triangular_prism-sequence-down-up
  object:
    shape: triangular_prism
    mass: 0.25105427356326454
    friction: 0.7947846538639115
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.489605339185653
    onset: 0.5
    duration: 1.654808639861169
    rise: 0.7065651633579997
    off_axis_deg: 4.796633524327543
    tremor: 0.024004552282160134
  - kind: pull
    direction: up
    magnitude: 2.2349306288016444
    onset: 2.9548086398611693
    duration: 1.6903986302627123
    rise: 0.3737778146463366
    off_axis_deg: 8.173431770432273
    tremor: 0.0792345415144921
  - kind: pull
    direction: back
    magnitude: 4.590840028316908
    onset: 5.445207270123881
    duration: 1.6833968528780139
    rise: 0.37563593115669724
    off_axis_deg: 14.770268193243298
    tremor: 0.020839062116158907
  label: sequence
  faults: []
- name: triangular_prism-sequence-down-twist
  object:
    shape: triangular_prism
    mass: 0.12190858001742126
    friction: 1.0990953054922565
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.6240668731677093
    onset: 0.5
    duration: 1.716871870841766
    rise: 0.6575691750919699
    off_axis_deg: 4.689029849963342
    tremor: 0.034053912522070184
  - kind: torque
    axis: pitch
    magnitude: 0.014690796006618583
    onset: 3.016871870841766
    duration: 1.021306764276507
    rise: 0.22070708934505104
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.4197443967430607
    onset: 4.838178635118273
    duration: 1.397181096824235
    rise: 0.5891072038073415
    off_axis_deg: 9.883537403830855
    tremor: 0.005536932492040512
  label: sequence
  faults: []
- name: triangular_prism-sequence-down-bump
  object:
    shape: triangular_prism
    mass: 0.34042032759681795
    friction: 1.2285244597153944
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.1520787726157553
    onset: 0.5
    duration: 1.985011550645902
    rise: 0.7737667273958324
    off_axis_deg: 4.823969775548493
    tremor: 0.029209597052830265
  - kind: impulse
    direction: back
    magnitude: 6.602719662689403
    onset: 3.285011550645902
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.1870640007782916
    onset: 4.105011550645902
    duration: 1.977255014926495
    rise: 0.7323171971699833
    off_axis_deg: 1.2402247706695069
    tremor: 0.05636069588484487
  label: sequence
  faults: []
- name: triangular_prism-sequence-twist-front
  object:
    shape: triangular_prism
    mass: 0.19373489943972055
    friction: 0.8381240918514757
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.018136856282540477
    onset: 0.5
    duration: 1.5934122189890503
    rise: 0.49736207102758123
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 4.384992584871944
    onset: 2.8934122189890505
    duration: 1.7842681673085874
    rise: 0.2941967833060204
    off_axis_deg: 13.572601197974352
    tremor: 0.0011002235246614146
  - kind: pull
    direction: back
    magnitude: 4.786472482833821
    onset: 5.477680386297638
    duration: 1.5222397033208805
    rise: 0.5523558421378076
    off_axis_deg: 10.791417404240214
    tremor: 0.01287543747462637
  label: sequence
  faults: []
- name: triangular_prism-sequence-twist-up
  object:
    shape: triangular_prism
    mass: 0.16767083142839798
    friction: 1.0012192403298728
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.017625668887986834
    onset: 0.5
    duration: 1.5753321662576678
    rise: 0.5824037914016464
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 2.9637497258412218
    onset: 2.8753321662576674
    duration: 1.56109049231415
    rise: 0.32277917379960386
    off_axis_deg: 5.397631120706472
    tremor: 0.022962808024718173
  - kind: pull
    direction: back
    magnitude: 2.332794864620337
    onset: 5.236422658571818
    duration: 1.8168130272630905
    rise: 0.7039096079444445
    off_axis_deg: 2.4319875736714947
    tremor: 0.04477018688625895
  label: sequence
  faults: []
- name: triangular_prism-sequence-twist-down
  object:
    shape: triangular_prism
    mass: 0.20292277737764858
    friction: 0.7357553618234464
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.02395506106407968
    onset: 0.5
    duration: 1.4787041869791053
    rise: 0.4613029587112174
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 4.1426445601590665
    onset: 2.7787041869791054
    duration: 1.723598811490258
    rise: 0.5658398615263286
    off_axis_deg: 16.235109467327664
    tremor: 0.029045803485005742
  - kind: pull
    direction: back
    magnitude: 3.9647041614017726
    onset: 5.302302998469363
    duration: 2.0713575690085193
    rise: 0.6061263453239649
    off_axis_deg: 19.506515745751127
    tremor: 0.04185910803984434
  label: sequence
  faults: []
- name: triangular_prism-sequence-twist-bump
  object:
    shape: triangular_prism
    mass: 0.4910040460216636
    friction: 1.0182097655741136
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.03612579694381784
    onset: 0.5
    duration: 1.2334668159774176
    rise: 0.3618370213820533
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: impulse
    direction: down
    magnitude: 8.835463790602763
    onset: 2.533466815977418
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.743101692547052
    onset: 3.353466815977418
    duration: 1.4484888896538406
    rise: 0.49123030667713646
    off_axis_deg: 7.511731755474777
    tremor: 0.060041859628207406
  label: sequence
  faults: []
- name: triangular_prism-sequence-bump-front
  object:
    shape: triangular_prism
    mass: 0.22198311046481173
    friction: 1.094350692869035
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 5.065624850109888
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 2.2488746918761557
    onset: 1.32
    duration: 1.447443924886321
    rise: 0.30603508244692273
    off_axis_deg: 19.731897620185418
    tremor: 0.05565575937045899
  - kind: pull
    direction: back
    magnitude: 2.203284970415328
    onset: 3.5674439248863212
    duration: 1.4722268612183875
    rise: 0.26860769397221546
    off_axis_deg: 5.920949887462115
    tremor: 0.05472265911955159
  label: sequence
  faults: []
- name: triangular_prism-sequence-bump-up
  object:
    shape: triangular_prism
    mass: 0.14975301465621407
    friction: 1.1597207893825163
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 5.094609495188823
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 4.121252100612913
    onset: 1.32
    duration: 1.515843600943894
    rise: 0.4044632238302396
    off_axis_deg: 15.484083146137566
    tremor: 0.07467586557572646
  - kind: pull
    direction: back
    magnitude: 3.0524372830525923
    onset: 3.635843600943894
    duration: 1.7244054882317426
    rise: 0.7730073214963946
    off_axis_deg: 2.2777973416461794
    tremor: 0.01985872105705185
  label: sequence
  faults: []
- name: triangular_prism-sequence-bump-down
  object:
    shape: triangular_prism
    mass: 0.434310862576012
    friction: 0.6897195492778091
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 7.891627054907472
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 2.8609824302973648
    onset: 1.32
    duration: 1.9329525946882682
    rise: 0.7101485592100336
    off_axis_deg: 0.4008846116185394
    tremor: 0.07537950030203656
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.052952594688268
    duration: 1.7209923837604002
    rise: 0.437619461263291
    off_axis_deg: 12.653886508737667
    tremor: 0.05753734175150286
  label: sequence
  faults: []
- name: triangular_prism-sequence-bump-twist
  object:
    shape: triangular_prism
    mass: 0.2720813620914285
    friction: 1.3838022109692556
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 5.7607444821438945
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: torque
    axis: -roll
    magnitude: 0.03252750281642015
    onset: 1.32
    duration: 1.0071945070868376
    rise: 0.22945597831413156
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.1271945070868377
    duration: 1.5931702146356064
    rise: 0.5734420728808929
    off_axis_deg: 17.3399670920496
    tremor: 0.07205733192813032
  label: sequence
  faults: []
- name: sphere-back-0
  object:
    shape: sphere
    mass: 0.20636229701695624
    friction: 0.9907666711542353
  sensor_noise: 0.886586582966674
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.5463783891471063
    onset: 0.5
    duration: 1.5865658501564763
    rise: 0.30433467914284407
    off_axis_deg: 9.91957675902497
    tremor: 0.06443325642508592
  label: back
  faults: []
- name: sphere-back-1
  object:
    shape: sphere
    mass: 0.46058253272806926
    friction: 0.7545113758567867
  sensor_noise: 1.0581338416357104
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.6727669883818144
    onset: 0.5
    duration: 1.8075820936615523
    rise: 0.5574327914775912
    off_axis_deg: 10.619011179501719
    tremor: 0.033688656341981205
  label: back
  faults: []
- name: sphere-back-2
  object:
    shape: sphere
    mass: 0.19044099827850958
    friction: 0.8701880650221973
  sensor_noise: 1.245449122110381
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.550300329700716
    onset: 0.5
    duration: 1.748235348401416
    rise: 0.7048290610722956
    off_axis_deg: 0.5796734471533305
    tremor: 0.04665043164899568
  label: back
  faults: []
- name: sphere-back-3
  object:
    shape: sphere
    mass: 0.1395638861291786
    friction: 0.6428493933463307
  sensor_noise: 1.6381542358119714
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.3648011432687843
    onset: 0.5
    duration: 1.8793696170720526
    rise: 0.6959002137694118
    off_axis_deg: 6.679471163741342
    tremor: 0.03553634565239586
  label: back
  faults: []
- name: sphere-back-4
  object:
    shape: sphere
    mass: 0.39420927709355186
    friction: 0.9146350682980936
  sensor_noise: 0.5687375607224754
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.310190298338123
    onset: 0.5
    duration: 1.7782328375826604
    rise: 0.7213932598240926
    off_axis_deg: 9.257814522330323
    tremor: 0.014084630260102609
  label: back
  faults: []
- name: sphere-back-5
  object:
    shape: sphere
    mass: 0.46700212966355387
    friction: 0.7596279227026236
  sensor_noise: 1.17841103715309
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.7836806547638595
    onset: 0.5
    duration: 1.6975540542358654
    rise: 0.7207290003637508
    off_axis_deg: 11.28259791583043
    tremor: 0.003664610640793793
  label: back
  faults: []
- name: sphere-back-6
  object:
    shape: sphere
    mass: 0.14723375095975239
    friction: 0.7926295686287927
  sensor_noise: 1.3556575673931368
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.326978294204558
    onset: 0.5
    duration: 1.4860226334112536
    rise: 0.47171793770577497
    off_axis_deg: 14.106440498872798
    tremor: 0.037943680356427326
  label: back
  faults: []
- name: sphere-back-7
  object:
    shape: sphere
    mass: 0.28045280372572384
    friction: 0.5902038992610696
  sensor_noise: 0.707580254835005
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.598230008081886
    onset: 0.5
    duration: 1.5995916250995734
    rise: 0.37608801182088913
    off_axis_deg: 7.866067107681733
    tremor: 0.02745264779792973
  label: back
  faults: []
- name: sphere-back-8
  object:
    shape: sphere
    mass: 0.37941698981684785
    friction: 0.5581285105213907
  sensor_noise: 1.0185069165737484
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.8872316137297909
    onset: 0.5
    duration: 1.0637484632395466
    rise: 0.21651604037812908
    off_axis_deg: 2.9123862565840586
    tremor: 0.05160744790314103
  label: back
  faults: []
- name: sphere-back-9
  object:
    shape: sphere
    mass: 0.4200869739231186
    friction: 0.871394488320145
  sensor_noise: 0.6636591151053884
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.7616144486331544
    onset: 0.5
    duration: 1.9442950467797955
    rise: 0.7067305421796746
    off_axis_deg: 3.574386882304954
    tremor: 0.04851195513423756
  label: back
  faults: []
- name: sphere-back-10
  object:
    shape: sphere
    mass: 0.4964781445695199
    friction: 0.6183410475234327
  sensor_noise: 1.5094782495846628
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.163944350500433
    onset: 0.5
    duration: 2.0825157213938983
    rise: 0.79892883786627
    off_axis_deg: 14.569737029114954
    tremor: 0.03964769918463119
  label: back
  faults: []
- name: sphere-back-11
  object:
    shape: sphere
    mass: 0.3510892136952467
    friction: 0.907947494680794
  sensor_noise: 1.9137449274014282
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.053824763942653
    onset: 0.5
    duration: 1.6625451096555834
    rise: 0.5798177114417591
    off_axis_deg: 10.527597270660769
    tremor: 0.02011355316771436
  label: back
  faults: []
- name: sphere-back-12
  object:
    shape: sphere
    mass: 0.4991879577114824
    friction: 1.353229557882604
  sensor_noise: 0.5846741452644368
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.133779123798833
    onset: 0.5
    duration: 1.7607260454506064
    rise: 0.3600772915056458
    off_axis_deg: 6.6389211232899825
    tremor: 0.03328128913563291
  label: back
  faults: []
- name: sphere-back-13
  object:
    shape: sphere
    mass: 0.10356947490622048
    friction: 1.2754142344615094
  sensor_noise: 1.420810116695588
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.3457246929923872
    onset: 0.5
    duration: 1.857823315346107
    rise: 0.5212916164263024
    off_axis_deg: 2.164415916250917
    tremor: 0.04226077858558588
  label: back
  faults: []
- name: sphere-back-14
  object:
    shape: sphere
    mass: 0.41136598454292345
    friction: 1.0597566099804936
  sensor_noise: 1.8130765961298798
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.3371631132475477
    onset: 0.5
    duration: 1.7963193339568932
    rise: 0.4651243954158773
    off_axis_deg: 7.593149506563879
    tremor: 0.051683324235461514
  label: back
  faults: []
- name: sphere-back-15
  object:
    shape: sphere
    mass: 0.1685134842921573
    friction: 1.2355417532363902
  sensor_noise: 0.9979561820366731
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.455008277095696
    onset: 0.5
    duration: 1.8086420242868915
    rise: 0.7827732356799093
    off_axis_deg: 5.465160247866725
    tremor: 0.06068303319867527
  label: back
  faults: []
- name: sphere-front-0
  object:
    shape: sphere
    mass: 0.32228263251694544
    friction: 0.9961611975663294
  sensor_noise: 0.7614250639373692
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.963552497067554
    onset: 0.5
    duration: 2.19111833794814
    rise: 0.731773259185934
    off_axis_deg: 15.968993482654405
    tremor: 0.07322716595718816
  label: front
  faults: []
- name: sphere-front-1
  object:
    shape: sphere
    mass: 0.39248407874295077
    friction: 1.1057211111414071
  sensor_noise: 0.5030775060864063
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.78410496168026
    onset: 0.5
    duration: 1.318591886604802
    rise: 0.5047062525620349
    off_axis_deg: 6.616747790593855
    tremor: 0.021579455037415256
  label: front
  faults: []
- name: sphere-front-2
  object:
    shape: sphere
    mass: 0.4249291030073995
    friction: 1.435804856922445
  sensor_noise: 0.5728545735660513
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.997627103296415
    onset: 0.5
    duration: 1.4968317057618148
    rise: 0.4639187384007973
    off_axis_deg: 9.066935542902257
    tremor: 0.06052579425731027
  label: front
  faults: []
- name: sphere-front-3
  object:
    shape: sphere
    mass: 0.4737273146411533
    friction: 0.60730346034469
  sensor_noise: 0.6640111874467927
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.7018262512235225
    onset: 0.5
    duration: 1.2700376446076176
    rise: 0.4383312816302724
    off_axis_deg: 17.088673913469382
    tremor: 0.02561121410443164
  label: front
  faults: []
- name: sphere-front-4
  object:
    shape: sphere
    mass: 0.11709968911407304
    friction: 0.7352966520202008
  sensor_noise: 1.5478726574083412
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.866715948912841
    onset: 0.5
    duration: 1.450918939989525
    rise: 0.6500525808698636
    off_axis_deg: 19.08834405465163
    tremor: 0.005174929516446527
  label: front
  faults: []
- name: sphere-front-5
  object:
    shape: sphere
    mass: 0.13187467342442105
    friction: 1.3059311297237275
  sensor_noise: 0.5401461606789411
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.6479028869809453
    onset: 0.5
    duration: 1.4523321637066218
    rise: 0.39179775260268934
    off_axis_deg: 19.708647706982013
    tremor: 0.01822132578162167
  label: front
  faults: []
- name: sphere-front-6
  object:
    shape: sphere
    mass: 0.33842061483742225
    friction: 1.498180090556958
  sensor_noise: 0.8415981858268653
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.693985408453292
    onset: 0.5
    duration: 1.3080668979946048
    rise: 0.2252278328693178
    off_axis_deg: 8.673192520285289
    tremor: 0.0042231331423697414
  label: front
  faults: []
- name: sphere-front-7
  object:
    shape: sphere
    mass: 0.12647203114274563
    friction: 1.244756849940141
  sensor_noise: 1.889569222321613
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.9249604764169237
    onset: 0.5
    duration: 1.663816118382422
    rise: 0.5612582427824386
    off_axis_deg: 2.2050638919894916
    tremor: 0.018199682470662202
  label: front
  faults: []
- name: sphere-front-8
  object:
    shape: sphere
    mass: 0.19889926242445455
    friction: 1.1785692856978378
  sensor_noise: 0.7450938513084926
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.681851173000291
    onset: 0.5
    duration: 1.4967911320706722
    rise: 0.31857252396132574
    off_axis_deg: 1.0706931803914466
    tremor: 0.0026762865005937808
  label: front
  faults: []
- name: sphere-front-9
  object:
    shape: sphere
    mass: 0.46685661351499164
    friction: 0.7781824237777907
  sensor_noise: 0.7078380576035639
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.349578212166116
    onset: 0.5
    duration: 2.1264452268007403
    rise: 0.6413334559415168
    off_axis_deg: 13.832217639685489
    tremor: 0.06855696948946773
  label: front
  faults: []
- name: sphere-front-10
  object:
    shape: sphere
    mass: 0.4787361780851841
    friction: 0.5403005007570464
  sensor_noise: 1.5970303978418112
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.4414039846809175
    onset: 0.5
    duration: 1.9795271936515324
    rise: 0.7507690606137667
    off_axis_deg: 9.162293361091006
    tremor: 0.07178612113816166
  label: front
  faults: []
- name: sphere-front-11
  object:
    shape: sphere
    mass: 0.06843493572893361
    friction: 1.0912910597699375
  sensor_noise: 1.7732631950736208
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.1401080824904195
    onset: 0.5
    duration: 1.7599271453303111
    rise: 0.7032424829990167
    off_axis_deg: 14.194978493945037
    tremor: 0.05763077330513786
  label: front
  faults: []
- name: sphere-front-12
  object:
    shape: sphere
    mass: 0.145013134145959
    friction: 1.3899917641695199
  sensor_noise: 1.4247594849524825
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.115735050288013
    onset: 0.5
    duration: 1.3321704112569588
    rise: 0.451146886812805
    off_axis_deg: 18.057235597640993
    tremor: 0.04997759823858648
  label: front
  faults: []
- name: sphere-front-13
  object:
    shape: sphere
    mass: 0.32114881893227915
    friction: 0.9385316125791383
  sensor_noise: 1.3897221746136152
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.0131441113957487
    onset: 0.5
    duration: 1.8330230949886825
    rise: 0.6117980826596796
    off_axis_deg: 6.006213963498997
    tremor: 4.727954577588456e-05
  label: front
  faults: []
- name: sphere-front-14
  object:
    shape: sphere
    mass: 0.10216834490638399
    friction: 1.3502165201964693
  sensor_noise: 0.5996716403360851
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.183395641126022
    onset: 0.5
    duration: 2.113431841593685
    rise: 0.6606342170465005
    off_axis_deg: 3.0390757026996784
    tremor: 0.04747764181014176
  label: front
  faults: []
- name: sphere-front-15
  object:
    shape: sphere
    mass: 0.40206438653634646
    friction: 1.2153826900176417
  sensor_noise: 0.9970715928290932
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.8591074109309664
    onset: 0.5
    duration: 1.8156343202448866
    rise: 0.686342365418342
    off_axis_deg: 15.030409271649553
    tremor: 0.03832452940639417
  label: front
  faults: []
- name: sphere-up-0
  object:
    shape: sphere
    mass: 0.2855987580968355
    friction: 0.8180263991862189
  sensor_noise: 1.083283470709782
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.868876446016094
    onset: 0.5
    duration: 2.0020546167228086
    rise: 0.5331127635121157
    off_axis_deg: 8.630297145251406
    tremor: 0.06887444549026372
  label: up
  faults: []
- name: sphere-up-1
  object:
    shape: sphere
    mass: 0.25656852261140545
    friction: 0.6141083956358244
  sensor_noise: 1.5039401472984846
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.838665133223026
    onset: 0.5
    duration: 1.6834202141802812
    rise: 0.335752662256286
    off_axis_deg: 0.6542160287542353
    tremor: 0.0026887576839598015
  label: up
  faults: []
- name: sphere-up-2
  object:
    shape: sphere
    mass: 0.1337824649760102
    friction: 1.450865857315406
  sensor_noise: 1.4565039965920075
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.7645233467776764
    onset: 0.5
    duration: 1.6391150822562417
    rise: 0.41991170806240513
    off_axis_deg: 10.004592976202396
    tremor: 0.07610539525098786
  label: up
  faults: []
- name: sphere-up-3
  object:
    shape: sphere
    mass: 0.4556900906043592
    friction: 0.5136790768837629
  sensor_noise: 0.8560502693812754
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.170155057981045
    onset: 0.5
    duration: 1.7979895774221948
    rise: 0.30207731571841084
    off_axis_deg: 18.341887401088165
    tremor: 0.06399914804953208
  label: up
  faults: []
- name: sphere-up-4
  object:
    shape: sphere
    mass: 0.07255198554392084
    friction: 0.5185800730914278
  sensor_noise: 0.7513388205634772
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.7379626522397156
    onset: 0.5
    duration: 1.722104743364687
    rise: 0.7690719252938445
    off_axis_deg: 14.552212348869663
    tremor: 0.0739593863979935
  label: up
  faults: []
- name: sphere-up-5
  object:
    shape: sphere
    mass: 0.320012918323512
    friction: 1.035806809202675
  sensor_noise: 1.803640477048055
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.7885350444978223
    onset: 0.5
    duration: 2.139947162159394
    rise: 0.789378920477966
    off_axis_deg: 6.373810558825667
    tremor: 0.0028372940765514798
  label: up
  faults: []
- name: sphere-up-6
  object:
    shape: sphere
    mass: 0.3063632192299334
    friction: 1.4052123966444445
  sensor_noise: 0.5405527291034755
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.0018434587524494
    onset: 0.5
    duration: 2.019433109255334
    rise: 0.6959475319076731
    off_axis_deg: 7.730010062526771
    tremor: 0.034245857821260696
  label: up
  faults: []
- name: sphere-up-7
  object:
    shape: sphere
    mass: 0.2984307663533832
    friction: 0.620177349443469
  sensor_noise: 1.3286136606749621
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.1578691910414056
    onset: 0.5
    duration: 1.638812371962332
    rise: 0.7006340236496957
    off_axis_deg: 14.403758175489518
    tremor: 0.06145197272617006
  label: up
  faults: []
- name: sphere-up-8
  object:
    shape: sphere
    mass: 0.37010468074152497
    friction: 1.1887920701760768
  sensor_noise: 1.89379982320848
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.6190924079683158
    onset: 0.5
    duration: 1.0543596104361925
    rise: 0.2189477594631377
    off_axis_deg: 8.540216210665374
    tremor: 0.043919687077408426
  label: up
  faults: []
- name: sphere-up-9
  object:
    shape: sphere
    mass: 0.32498437071126357
    friction: 0.6040684821463578
  sensor_noise: 0.7467537654988675
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.883444085243713
    onset: 0.5
    duration: 1.482206530917452
    rise: 0.4780277196249804
    off_axis_deg: 6.781096113097225
    tremor: 0.06904428963604019
  label: up
  faults: []
- name: sphere-up-10
  object:
    shape: sphere
    mass: 0.3893344680065506
    friction: 1.3777598732838086
  sensor_noise: 1.4993995472457284
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.688840686213542
    onset: 0.5
    duration: 1.6025605925871471
    rise: 0.5183099294497138
    off_axis_deg: 15.539198174797175
    tremor: 0.06752536244312356
  label: up
  faults: []
- name: sphere-up-11
  object:
    shape: sphere
    mass: 0.17314949643744718
    friction: 0.7153738610445863
  sensor_noise: 1.1207257069861365
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.31635169543731
    onset: 0.5
    duration: 1.54820793169935
    rise: 0.3241208174052821
    off_axis_deg: 7.024793700005394
    tremor: 0.006049323438747925
  label: up
  faults: []
- name: sphere-up-12
  object:
    shape: sphere
    mass: 0.32866192378326714
    friction: 1.2242261444063343
  sensor_noise: 0.9580406483473234
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.248873309487894
    onset: 0.5
    duration: 1.7456623382871024
    rise: 0.7594475899100517
    off_axis_deg: 11.650865329592692
    tremor: 0.02476125500836533
  label: up
  faults: []
- name: sphere-up-13
  object:
    shape: sphere
    mass: 0.07203879470969445
    friction: 0.9136202458534188
  sensor_noise: 0.8147865164248309
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.0866461745714293
    onset: 0.5
    duration: 2.109931887305952
    rise: 0.7372216873311752
    off_axis_deg: 3.690742939454432
    tremor: 0.06830068767925722
  label: up
  faults: []
- name: sphere-up-14
  object:
    shape: sphere
    mass: 0.11353968790699276
    friction: 0.5319885550601725
  sensor_noise: 0.60735907046064
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.237756753135975
    onset: 0.5
    duration: 1.5830523029847325
    rise: 0.4658338240622715
    off_axis_deg: 6.0172340532382895
    tremor: 0.048433238683304916
  label: up
  faults: []
- name: sphere-up-15
  object:
    shape: sphere
    mass: 0.39457938485177324
    friction: 0.7030821574349244
  sensor_noise: 1.2432388182982033
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.7394631547635746
    onset: 0.5
    duration: 1.619260278118009
    rise: 0.22745793450120844
    off_axis_deg: 9.667964339851732
    tremor: 0.06691153269128498
  label: up
  faults: []
- name: sphere-down-0
  object:
    shape: sphere
    mass: 0.2917742711360839
    friction: 1.3166757541365162
  sensor_noise: 1.1314786718052932
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.491069960481738
    onset: 0.5
    duration: 1.2036811462599073
    rise: 0.26809339776649477
    off_axis_deg: 15.368969197686068
    tremor: 0.03081147228510769
  label: down
  faults: []
- name: sphere-down-1
  object:
    shape: sphere
    mass: 0.35168986845971983
    friction: 1.4383610431954366
  sensor_noise: 1.3762294832055701
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.0672489982415296
    onset: 0.5
    duration: 1.2227195949410858
    rise: 0.21686206804071395
    off_axis_deg: 5.479318709932796
    tremor: 0.07140934115105894
  label: down
  faults: []
- name: sphere-down-2
  object:
    shape: sphere
    mass: 0.1900002024967441
    friction: 0.7090108388013608
  sensor_noise: 0.628775556676892
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.143943073692112
    onset: 0.5
    duration: 1.527841965008966
    rise: 0.3348862027753038
    off_axis_deg: 13.736139233244366
    tremor: 0.02436846831023604
  label: down
  faults: []
- name: sphere-down-3
  object:
    shape: sphere
    mass: 0.3990283719819206
    friction: 0.7953580992844446
  sensor_noise: 1.5946063905178138
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.4856799378458603
    onset: 0.5
    duration: 1.4948468591426551
    rise: 0.5111474167488175
    off_axis_deg: 15.962122223665782
    tremor: 0.022790287343595166
  label: down
  faults: []
- name: sphere-down-4
  object:
    shape: sphere
    mass: 0.42205985173110583
    friction: 0.9881832250247701
  sensor_noise: 1.7572894900832867
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.68970784341836
    onset: 0.5
    duration: 1.955292624607662
    rise: 0.7641099714310224
    off_axis_deg: 9.675545232462088
    tremor: 0.04764471210082159
  label: down
  faults: []
- name: sphere-down-5
  object:
    shape: sphere
    mass: 0.18928946642660172
    friction: 0.7430166320183652
  sensor_noise: 1.557109083359995
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.566551767434462
    onset: 0.5
    duration: 1.4438319969492048
    rise: 0.5360100293484624
    off_axis_deg: 8.684122316647054
    tremor: 0.042229406515005945
  label: down
  faults: []
- name: sphere-down-6
  object:
    shape: sphere
    mass: 0.43434637736820336
    friction: 1.2436767434155789
  sensor_noise: 1.2754730800370988
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.247733650872141
    onset: 0.5
    duration: 1.4645040357137076
    rise: 0.21971720709885442
    off_axis_deg: 5.474046104301498
    tremor: 0.02779211963178878
  label: down
  faults: []
- name: sphere-down-7
  object:
    shape: sphere
    mass: 0.08989527868450614
    friction: 1.3543984010260648
  sensor_noise: 1.9915056807524931
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.9580126353286733
    onset: 0.5
    duration: 1.5051477171716054
    rise: 0.3214621004882376
    off_axis_deg: 1.2076343742648321
    tremor: 0.05604512982478295
  label: down
  faults: []
- name: sphere-down-8
  object:
    shape: sphere
    mass: 0.14869867120253966
    friction: 0.6130688930780794
  sensor_noise: 1.3381026704145116
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.18290204528711
    onset: 0.5
    duration: 1.582655905260362
    rise: 0.47007352030020216
    off_axis_deg: 0.05619056025089275
    tremor: 0.04535629258067296
  label: down
  faults: []
- name: sphere-down-9
  object:
    shape: sphere
    mass: 0.24094283635678976
    friction: 0.7191748966769131
  sensor_noise: 0.5438309629604051
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.6367821835169658
    onset: 0.5
    duration: 1.9486167355390422
    rise: 0.7597687596821354
    off_axis_deg: 5.754599724314387
    tremor: 0.04992562219388711
  label: down
  faults: []
- name: sphere-down-10
  object:
    shape: sphere
    mass: 0.4651594906344794
    friction: 0.6098636839367323
  sensor_noise: 1.1228898480623035
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.0215586053717876
    onset: 0.5
    duration: 1.113120637591574
    rise: 0.2550881412152469
    off_axis_deg: 7.305717611083269
    tremor: 0.0334434370533246
  label: down
  faults: []
- name: sphere-down-11
  object:
    shape: sphere
    mass: 0.3372789718486568
    friction: 1.229776707920742
  sensor_noise: 0.9091001813987771
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.501075865294225
    onset: 0.5
    duration: 1.9297701762832902
    rise: 0.6214253915194559
    off_axis_deg: 7.581112931127616
    tremor: 0.015618617688862085
  label: down
  faults: []
- name: sphere-down-12
  object:
    shape: sphere
    mass: 0.4904148708189913
    friction: 1.2053793659780698
  sensor_noise: 0.7702040299239578
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.3064524828719755
    onset: 0.5
    duration: 2.096960110486424
    rise: 0.7302906748024518
    off_axis_deg: 7.101920764939981
    tremor: 0.05801583716155457
  label: down
  faults: []
- name: sphere-down-13
  object:
    shape: sphere
    mass: 0.12151838492737953
    friction: 0.9489061865079049
  sensor_noise: 1.3854908243672273
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.5156132129328523
    onset: 0.5
    duration: 1.522309112614257
    rise: 0.6081238307210115
    off_axis_deg: 16.915708655263188
    tremor: 0.06227949640085786
  label: down
  faults: []
- name: sphere-down-14
  object:
    shape: sphere
    mass: 0.09559671533870406
    friction: 0.8290996192297431
  sensor_noise: 0.5523385763697422
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.52003085914922
    onset: 0.5
    duration: 1.295393948308996
    rise: 0.2126816279606042
    off_axis_deg: 19.810971200239685
    tremor: 0.03490190030142644
  label: down
  faults: []
- name: sphere-down-15
  object:
    shape: sphere
    mass: 0.3299749268619366
    friction: 1.1335716155910753
  sensor_noise: 1.324547531975112
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.101938079162745
    onset: 0.5
    duration: 1.2654288441613637
    rise: 0.27337792830507324
    off_axis_deg: 15.050102729623342
    tremor: 0.013517873433448947
  label: down
  faults: []
- name: sphere-joint_grasp-0
  object:
    shape: sphere
    mass: 0.07836725226720037
    friction: 1.401595331048139
  sensor_noise: 1.5736874273765884
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4096744616125807
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08003677150162501
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-1
  object:
    shape: sphere
    mass: 0.25686575596404165
    friction: 0.8108923965845191
  sensor_noise: 1.180351901192696
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4962192639459424
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.024656227279718054
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-2
  object:
    shape: sphere
    mass: 0.498359375236434
    friction: 0.5768020146963199
  sensor_noise: 1.018202176365332
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.14209678997062586
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.047854783356684666
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-3
  object:
    shape: sphere
    mass: 0.49368056219222844
    friction: 0.5020120625947797
  sensor_noise: 0.7973957552374481
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.30034169673249056
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07494734253861912
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-4
  object:
    shape: sphere
    mass: 0.3559831749050241
    friction: 0.7439156947540086
  sensor_noise: 1.717976925942746
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.23493151886334251
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0664817607673544
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-5
  object:
    shape: sphere
    mass: 0.41919765307300905
    friction: 1.1904102448976988
  sensor_noise: 1.2422112087319033
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1335733699648166
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.021250556365073045
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-6
  object:
    shape: sphere
    mass: 0.09322687214225363
    friction: 0.9630324521724118
  sensor_noise: 1.2333773089860964
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3421290842273067
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06704929421855227
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-7
  object:
    shape: sphere
    mass: 0.11282048783212603
    friction: 0.9190020694389913
  sensor_noise: 0.6251223089312962
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4288216604031848
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06545332897312914
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-8
  object:
    shape: sphere
    mass: 0.3660798385838371
    friction: 1.4257264841488064
  sensor_noise: 1.8104343703855394
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.17966738929398296
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05663386846949851
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-9
  object:
    shape: sphere
    mass: 0.2858020712332396
    friction: 1.3579409646451785
  sensor_noise: 1.906784000904412
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.27997521346501797
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07691879971549365
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-10
  object:
    shape: sphere
    mass: 0.1405431890090844
    friction: 0.5253231783524662
  sensor_noise: 0.917947174629633
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.40593513099147527
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03559632343315603
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-11
  object:
    shape: sphere
    mass: 0.16557884275219112
    friction: 1.3731877850803964
  sensor_noise: 1.2910409025453387
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.19780392753832327
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07616406200007068
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-12
  object:
    shape: sphere
    mass: 0.4630067910047581
    friction: 0.9715733966534592
  sensor_noise: 1.368272891448441
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.16322828757460195
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.02486158545587111
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-13
  object:
    shape: sphere
    mass: 0.49448776776078807
    friction: 1.178086295328718
  sensor_noise: 0.7768693201848356
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.40303207860132095
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08492028960422991
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-14
  object:
    shape: sphere
    mass: 0.3872480936187318
    friction: 1.0925693016921851
  sensor_noise: 1.655230263467151
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.32523041459009044
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09927339481872459
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-15
  object:
    shape: sphere
    mass: 0.0706295323111216
    friction: 0.8726945297169187
  sensor_noise: 0.9584788167263627
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.18943144829952532
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07288140919262175
  label: joint_grasp
  faults: []
- name: sphere-twist-0
  object:
    shape: sphere
    mass: 0.24248358411527876
    friction: 0.7457336597645488
  sensor_noise: 0.6664183774842437
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.022468669574976695
    onset: 0.5
    duration: 1.2530401793097343
    rise: 0.4285771028749807
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-1
  object:
    shape: sphere
    mass: 0.23656733403568858
    friction: 1.3060392657270723
  sensor_noise: 0.5871882587350681
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.013795764774362644
    onset: 0.5
    duration: 1.6094080600139755
    rise: 0.4379412440838519
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-2
  object:
    shape: sphere
    mass: 0.06599985655563287
    friction: 1.0719306103544328
  sensor_noise: 1.9076659945818608
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.02159163930986068
    onset: 0.5
    duration: 1.1004056131798983
    rise: 0.30565820289082485
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-3
  object:
    shape: sphere
    mass: 0.48031874042927664
    friction: 1.2023867314163812
  sensor_noise: 1.2298552293420584
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.030980451613558425
    onset: 0.5
    duration: 1.013904998994934
    rise: 0.2882452884875997
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-4
  object:
    shape: sphere
    mass: 0.4845968323128659
    friction: 0.5535676909838001
  sensor_noise: 1.7068234455538902
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.03964174703967236
    onset: 0.5
    duration: 1.1005032228163194
    rise: 0.38142724599580496
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-5
  object:
    shape: sphere
    mass: 0.14222162766810942
    friction: 1.355691989875639
  sensor_noise: 0.7452607303509584
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.02326278418592877
    onset: 0.5
    duration: 0.9734865513196804
    rise: 0.36723370611139405
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-6
  object:
    shape: sphere
    mass: 0.255459484786743
    friction: 0.6456470319533469
  sensor_noise: 1.8907250731850045
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.03198046670625789
    onset: 0.5
    duration: 1.309630080953586
    rise: 0.5451684069261726
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-7
  object:
    shape: sphere
    mass: 0.4084867603177668
    friction: 1.1038095316421659
  sensor_noise: 0.6661526785719539
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.01667077878121174
    onset: 0.5
    duration: 1.066673313461513
    rise: 0.30660249387377647
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-8
  object:
    shape: sphere
    mass: 0.19801634465030743
    friction: 0.9080431807574739
  sensor_noise: 1.3562831277954028
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.03962953227995097
    onset: 0.5
    duration: 1.2396243770675364
    rise: 0.49653108163712206
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-9
  object:
    shape: sphere
    mass: 0.18609040359727191
    friction: 0.6512459133964168
  sensor_noise: 0.9913437275738082
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.03616401164830477
    onset: 0.5
    duration: 1.222739321098667
    rise: 0.578728128613867
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-10
  object:
    shape: sphere
    mass: 0.48052591346366624
    friction: 0.8715116321051999
  sensor_noise: 0.8122316687305545
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.028490750848380805
    onset: 0.5
    duration: 1.246552922679458
    rise: 0.30170885241515344
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-11
  object:
    shape: sphere
    mass: 0.24841977820712013
    friction: 1.0959249202610595
  sensor_noise: 1.1070012990936657
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.03608267084092668
    onset: 0.5
    duration: 1.4218489354644084
    rise: 0.5529066604839061
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-12
  object:
    shape: sphere
    mass: 0.24595517608206352
    friction: 0.8558900531705316
  sensor_noise: 1.6460066903373454
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.03602037346227392
    onset: 0.5
    duration: 1.1739651813346301
    rise: 0.35224365063170865
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-13
  object:
    shape: sphere
    mass: 0.05877452031044491
    friction: 1.2488228671072972
  sensor_noise: 1.7307279301722585
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.022675774904547516
    onset: 0.5
    duration: 1.3047741590741264
    rise: 0.20396609193080462
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-14
  object:
    shape: sphere
    mass: 0.39902045161540284
    friction: 0.5445067747576932
  sensor_noise: 1.5479839476922632
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.02473550912007246
    onset: 0.5
    duration: 1.118064882433459
    rise: 0.47372739905389977
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-15
  object:
    shape: sphere
    mass: 0.32036227299985176
    friction: 1.4484770618690819
  sensor_noise: 1.909269671106794
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.032991244890122874
    onset: 0.5
    duration: 1.3947257466936125
    rise: 0.5739563757968744
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-bump-0
  object:
    shape: sphere
    mass: 0.43962111764693473
    friction: 0.8921013369003589
  sensor_noise: 1.90619408918003
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 3.9478995718194008
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-1
  object:
    shape: sphere
    mass: 0.1873352134886796
    friction: 1.1967821497631999
  sensor_noise: 1.3675080675647469
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 8.437028733774515
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-2
  object:
    shape: sphere
    mass: 0.4194711285185338
    friction: 1.3794282257319368
  sensor_noise: 1.5366239135529551
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 6.8194002561510665
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-3
  object:
    shape: sphere
    mass: 0.25648097254475843
    friction: 0.5278351898072424
  sensor_noise: 1.4670657638849929
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 4.525564710822053
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-4
  object:
    shape: sphere
    mass: 0.1419245116429518
    friction: 1.4415140579682744
  sensor_noise: 1.5558615555619804
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 6.39750918026818
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-5
  object:
    shape: sphere
    mass: 0.17281204774531386
    friction: 1.2606300954747451
  sensor_noise: 0.9811573468857028
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 9.100107029054968
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-6
  object:
    shape: sphere
    mass: 0.14795048210127976
    friction: 1.1159417094136401
  sensor_noise: 0.9337802513653137
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 3.419775800916746
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-7
  object:
    shape: sphere
    mass: 0.4530247677507288
    friction: 0.7131165191078611
  sensor_noise: 1.2644013273229227
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 8.962185090372131
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-8
  object:
    shape: sphere
    mass: 0.4977267968459121
    friction: 0.5193251370372743
  sensor_noise: 1.4705340886531943
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 9.434599895905865
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-9
  object:
    shape: sphere
    mass: 0.19860948172947585
    friction: 1.240275833202476
  sensor_noise: 1.4310267191078598
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 6.319438938791396
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-10
  object:
    shape: sphere
    mass: 0.16547594526228965
    friction: 1.499264693536241
  sensor_noise: 1.7959535120110415
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 5.817124668758294
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-11
  object:
    shape: sphere
    mass: 0.08839210478639313
    friction: 1.0138601574594763
  sensor_noise: 1.2801782825311114
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 3.3933029712576386
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-12
  object:
    shape: sphere
    mass: 0.45845757803409254
    friction: 0.8133438962969283
  sensor_noise: 1.6359240356366802
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 4.101332950896053
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-13
  object:
    shape: sphere
    mass: 0.14287663511655344
    friction: 0.8625811378833219
  sensor_noise: 1.5802417544234482
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 9.10893591576389
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-14
  object:
    shape: sphere
    mass: 0.18210606600335383
    friction: 1.1795489900456464
  sensor_noise: 1.4070611933173358
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 9.452581481152608
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-15
  object:
    shape: sphere
    mass: 0.1549585301277539
    friction: 0.9170900063666863
  sensor_noise: 1.981786128681856
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 6.462113687383181
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-insist-0
  object:
    shape: sphere
    mass: 0.2246660701454138
    friction: 1.114694857675857
  sensor_noise: 0.5065280753119816
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.8582164769644915
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 13.989149508921336
    tremor: 0.07120054187743315
    rate: 3.1776610784132036
  label: back
  faults: []
- name: sphere-insist-1
  object:
    shape: sphere
    mass: 0.32869855322244285
    friction: 0.9739011492535403
  sensor_noise: 1.6367862175579622
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.900980670564284
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 13.694365287398586
    tremor: 0.004812539509046126
    rate: 2.3813823933981872
  label: back
  faults: []
- name: sphere-insist-2
  object:
    shape: sphere
    mass: 0.08576480116593728
    friction: 0.9163147600179211
  sensor_noise: 0.8910882969391367
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.6659062634771
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 19.686405598197332
    tremor: 0.04428313766787771
    rate: 2.414261477833218
  label: back
  faults: []
- name: sphere-insist-3
  object:
    shape: sphere
    mass: 0.27930522574575983
    friction: 1.425035781561015
  sensor_noise: 1.4685689776553787
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.28257921593126
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 8.250490207148536
    tremor: 0.0462577564304988
    rate: 2.4712173422663106
  label: back
  faults: []
- name: sphere-insist-4
  object:
    shape: sphere
    mass: 0.26652696713629087
    friction: 0.8938976545972157
  sensor_noise: 0.8666231860742089
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.268998295524877
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.7001704458124602
    tremor: 0.062085416380317233
    rate: 7.006929614166611
  label: back
  faults: []
- name: sphere-insist-5
  object:
    shape: sphere
    mass: 0.2726731714763284
    friction: 1.2252672511252884
  sensor_noise: 0.5893435412143533
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.7242837969406235
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 4.889300999985748
    tremor: 0.03725662578074942
    rate: 9.13192659493802
  label: back
  faults: []
- name: sphere-insist-6
  object:
    shape: sphere
    mass: 0.10824092546442174
    friction: 0.5449401732997828
  sensor_noise: 1.8652290367527216
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.643490877134413
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 17.961159454649827
    tremor: 0.008839451878147688
    rate: 2.335211880251114
  label: back
  faults: []
- name: sphere-insist-7
  object:
    shape: sphere
    mass: 0.47907743939474795
    friction: 0.9826673161619522
  sensor_noise: 1.4642389160271514
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.499208398389704
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 10.67281925584165
    tremor: 0.06582470635051375
    rate: 2.2428000867602096
  label: back
  faults: []
- name: sphere-insist-8
  object:
    shape: sphere
    mass: 0.38775223247859286
    friction: 1.026549609149637
  sensor_noise: 1.2736852367211782
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.2929845686928
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 2.2151050410158923
    tremor: 0.07769045994236341
    rate: 2.2957500783271003
  label: back
  faults: []
- name: sphere-insist-9
  object:
    shape: sphere
    mass: 0.11833618890846043
    friction: 1.1209483167349221
  sensor_noise: 1.939986179674948
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.531218097259427
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 18.740931930101567
    tremor: 0.0004032091477189059
    rate: 8.12408118887881
  label: back
  faults: []
- name: sphere-insist-10
  object:
    shape: sphere
    mass: 0.3100945741535958
    friction: 0.5986872340414693
  sensor_noise: 1.446703479462442
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.915414999833576
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.804678758068462
    tremor: 0.04776643739303523
    rate: 8.009901091494402
  label: back
  faults: []
- name: sphere-insist-11
  object:
    shape: sphere
    mass: 0.15207360186391544
    friction: 1.3521093626923277
  sensor_noise: 1.1862200999229024
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.820789370648243
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 5.770622293333645
    tremor: 0.03896460192219704
    rate: 5.224362427815238
  label: back
  faults: []
- name: sphere-insist-12
  object:
    shape: sphere
    mass: 0.2856249440967585
    friction: 0.5654365657347069
  sensor_noise: 1.0433744475476203
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.659269788944332
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 13.053269516755934
    tremor: 0.06804114270428432
    rate: 4.714121249931874
  label: back
  faults: []
- name: sphere-insist-13
  object:
    shape: sphere
    mass: 0.16424751074755217
    friction: 0.782643738255105
  sensor_noise: 1.8791559871684211
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 6.150688045093279
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 14.882094109666479
    tremor: 0.07972684888198589
    rate: 2.8104452172002734
  label: back
  faults: []
- name: sphere-insist-14
  object:
    shape: sphere
    mass: 0.45004045619362354
    friction: 1.3356460221686386
  sensor_noise: 1.7164487296678002
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 7.993807082848116
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 12.859488138433095
    tremor: 0.02206819355863912
    rate: 8.620700458022691
  label: back
  faults: []
- name: sphere-insist-15
  object:
    shape: sphere
    mass: 0.4897051722476688
    friction: 0.973068653330542
  sensor_noise: 1.73311352439238
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: insist
    direction: back
    magnitude: 4.125157716405539
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 5.186220182825525
    tremor: 0.008789049584209474
    rate: 2.9109963395320353
  label: back
  faults: []
- name: sphere-approach-0
  object:
    shape: sphere
    mass: 0.25714333920470184
    friction: 0.8507379826989271
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2462619489177011
    displacement:
    - -0.1798714727285959
    - -0.19184047104345117
    - 0.4355160951830325
    turn_deg:
    - 23.843188657048824
    - -12.934107991816404
    - 13.900930172326554
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.7465305630473904
    onset: 1.887583686731414
    duration: 1.9056872472793451
    rise: 0.4847408864873491
    off_axis_deg: 11.395589190077512
    tremor: 0.07834367415042812
  label: approach
  faults: []
- name: sphere-approach-1
  object:
    shape: sphere
    mass: 0.3687866957922752
    friction: 1.4649032644561797
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8800209596061745
    displacement:
    - 0.4487718975122949
    - 0.25102394267224604
    - -0.016642515860204633
    turn_deg:
    - 12.191265494013003
    - 13.931594659046825
    - -33.41934764206441
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.9149426194454664
    onset: 1.5084819126150917
    duration: 2.0855698899212927
    rise: 0.7024027243287227
    off_axis_deg: 3.305406760185272
    tremor: 0.05931404229982494
  label: approach
  faults: []
- name: sphere-approach-2
  object:
    shape: sphere
    mass: 0.21017975091983282
    friction: 1.3551547057971787
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.6586845242311551
    displacement:
    - 0.14683659774050792
    - 0.19922323787459134
    - 0.08104654477957461
    turn_deg:
    - -12.426301831649894
    - -9.285230235115556
    - -73.55746380174496
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.5061820107942276
    onset: 1.7781164896358899
    duration: 1.3844097737335848
    rise: 0.20818040023923978
    off_axis_deg: 0.5874916344129821
    tremor: 0.027444723898480287
  label: approach
  faults: []
- name: sphere-approach-3
  object:
    shape: sphere
    mass: 0.27820312058957836
    friction: 0.8587535943950501
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1037674026419115
    displacement:
    - 0.15113238706265333
    - -0.3626653231853735
    - 0.24205068488653797
    turn_deg:
    - -15.157453645666887
    - -9.291204388214739
    - -1.936190334564344
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0249911182907807
    onset: 1.6904252326915423
    duration: 1.9321597690214765
    rise: 0.483895845687832
    off_axis_deg: 4.460920493926364
    tremor: 0.03975502273609965
  label: approach
  faults: []
- name: sphere-approach-4
  object:
    shape: sphere
    mass: 0.3242435286209504
    friction: 0.882266582347417
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2634151710428887
    displacement:
    - -0.06820088539683783
    - -0.20090513882808697
    - 0.5303403147375748
    turn_deg:
    - 9.851641545466897
    - 9.590193263110518
    - 9.886680416873958
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.470984983666406
    onset: 1.8396940847035503
    duration: 1.656829600126996
    rise: 0.7304276250223976
    off_axis_deg: 1.1766679726488594
    tremor: 0.029906726043612386
  label: approach
  faults: []
- name: sphere-approach-5
  object:
    shape: sphere
    mass: 0.4065705841074836
    friction: 0.9764140643150543
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.283052211037913
    displacement:
    - -0.3349230193384877
    - 0.40753730585809456
    - 0.19339942650277578
    turn_deg:
    - -8.6387608780185
    - 4.184306753414179
    - -39.35917130006067
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.0646800933170617
    onset: 2.147479745672854
    duration: 1.1260557734370364
    rise: 0.26532954878214227
    off_axis_deg: 0.9025541098843348
    tremor: 0.04667097442148534
  label: approach
  faults: []
- name: sphere-approach-6
  object:
    shape: sphere
    mass: 0.1465033010931799
    friction: 0.6232203917685046
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.6503160211747273
    displacement:
    - -0.11440420948898783
    - 0.014707744397899496
    - -0.20444229492849125
    turn_deg:
    - 5.175543213138448
    - 3.2855963111321898
    - -25.204698889068382
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.2480451095097553
    duration: 2.0136301791576976
    rise: 0.632949298471168
    off_axis_deg: 14.38820083801895
    tremor: 0.0637847975418079
  label: approach
  faults: []
- name: sphere-approach-7
  object:
    shape: sphere
    mass: 0.30365960076827886
    friction: 0.8995372377722421
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8966808440387525
    displacement:
    - -0.3650862079911713
    - -0.032486897410633285
    - -0.37467543105052487
    turn_deg:
    - -13.253538982150056
    - -9.312729193043305
    - -78.54755306099781
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.4444243752198824
    onset: 2.3056532888549097
    duration: 1.6816231697069295
    rise: 0.30911724540390656
    off_axis_deg: 13.028863695918286
    tremor: 0.018265533189257645
  label: approach
  faults: []
- name: sphere-approach-8
  object:
    shape: sphere
    mass: 0.389968099095131
    friction: 1.2232966784390693
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9686359141543457
    displacement:
    - -0.29620547679883863
    - -0.17919929298205556
    - -0.09386546533388451
    turn_deg:
    - -3.4234656353993222
    - 23.93070825797682
    - 23.72209794548347
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.690693870513894
    onset: 2.138050356444884
    duration: 1.5604249482854413
    rise: 0.23500763769779204
    off_axis_deg: 1.0549674855590618
    tremor: 0.015027136859397805
  label: approach
  faults: []
- name: sphere-approach-9
  object:
    shape: sphere
    mass: 0.40034625872812357
    friction: 1.4806244410259737
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1134023156587447
    displacement:
    - 0.14705677350362034
    - -0.15728735289704665
    - -0.46377605217513096
    turn_deg:
    - -1.4621830083187783
    - 1.1203264366335277
    - 15.42997619731436
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.300473913946323
    onset: 2.5506730076825024
    duration: 1.2274373685039457
    rise: 0.26289704276001913
    off_axis_deg: 14.327585920235897
    tremor: 0.01907495756197859
  label: approach
  faults: []
- name: sphere-approach-10
  object:
    shape: sphere
    mass: 0.32789772458747257
    friction: 1.158619523885601
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2702814779212401
    displacement:
    - 0.2139996490583661
    - 0.4757056742757057
    - -0.1267683981450322
    turn_deg:
    - -9.000859684593932
    - 16.210452271034594
    - 12.179417785510196
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.25421415012708
    onset: 2.74912901342788
    duration: 1.8588067063698996
    rise: 0.7445195796608861
    off_axis_deg: 12.087493764032146
    tremor: 0.05291876196283053
  label: approach
  faults: []
- name: sphere-approach-11
  object:
    shape: sphere
    mass: 0.3128791108351576
    friction: 0.8782505266151494
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7682301121146206
    displacement:
    - -0.07693573479469086
    - 0.18928179601684153
    - -0.2505374054941908
    turn_deg:
    - 1.4090819762410491
    - -13.27907106176104
    - -27.997303622875783
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.371119828283499
    onset: 1.8640075311492903
    duration: 1.5396992064779038
    rise: 0.23549660625623536
    off_axis_deg: 0.6404480981713045
    tremor: 0.07857773306860802
  label: approach
  faults: []
- name: sphere-approach-12
  object:
    shape: sphere
    mass: 0.21690418858804555
    friction: 0.5965132477900401
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2831278725365927
    displacement:
    - -0.15313754507085617
    - 0.25316429604295276
    - -0.4738726047627412
    turn_deg:
    - -24.816379795013596
    - -6.586216567449314
    - -45.35961179200957
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.067146304317547
    onset: 2.5284452758896054
    duration: 1.4923801327933333
    rise: 0.24830851920435593
    off_axis_deg: 9.626152601532374
    tremor: 0.008625168186035195
  label: approach
  faults: []
- name: sphere-approach-13
  object:
    shape: sphere
    mass: 0.4540252075709015
    friction: 1.3557330284157305
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.6926984628249548
    displacement:
    - 0.2552580913841222
    - 0.13565587914691582
    - 0.012114238046650197
    turn_deg:
    - -5.3643942916229355
    - -14.573999342900176
    - -29.64161675873934
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.75253294845027
    onset: 1.6926250550070354
    duration: 1.9596378061908912
    rise: 0.6368729792929994
    off_axis_deg: 14.183097820309701
    tremor: 0.020936265960141354
  label: approach
  faults: []
- name: sphere-approach-14
  object:
    shape: sphere
    mass: 0.3649034423115753
    friction: 1.4281691727156018
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8858225446826182
    displacement:
    - 0.2191494773127699
    - -0.11465278524159271
    - 0.07779661658547664
    turn_deg:
    - 9.849861964830282
    - -14.460232319587275
    - -61.02415561581947
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.5755517865904272
    duration: 1.452398433268708
    rise: 0.3679642924976131
    off_axis_deg: 18.20951267287158
    tremor: 0.03776668619970029
  label: approach
  faults: []
- name: sphere-approach-15
  object:
    shape: sphere
    mass: 0.29016546827968975
    friction: 0.6713191437518875
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.938784943264495
    displacement:
    - 0.5592900505803654
    - 0.10581207869552199
    - -0.08899202202643376
    turn_deg:
    - 18.0725354528552
    - -15.589286985738296
    - -42.4607648663592
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.581136875876501
    onset: 1.5981885598573855
    duration: 1.4892241725910262
    rise: 0.34381782112472736
    off_axis_deg: 9.532044379559254
    tremor: 0.031209484732318913
  label: approach
  faults: []
- name: sphere-sequence-front-up
  object:
    shape: sphere
    mass: 0.20175671106847481
    friction: 1.4076662231476411
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.4400949800772054
    onset: 0.5
    duration: 1.7852292176477964
    rise: 0.5509546173114868
    off_axis_deg: 16.563556582948586
    tremor: 0.06181394970409954
  - kind: pull
    direction: up
    magnitude: 2.2420757927914
    onset: 3.0852292176477967
    duration: 2.14235241271958
    rise: 0.6486686651281885
    off_axis_deg: 11.183552264778726
    tremor: 0.013614021820900178
  - kind: pull
    direction: back
    magnitude: 4.6775263377921705
    onset: 6.027581630367377
    duration: 1.382470935508772
    rise: 0.4605140060621871
    off_axis_deg: 3.4042627218768007
    tremor: 1.3701449178347147e-05
  label: sequence
  faults: []
- name: sphere-sequence-front-down
  object:
    shape: sphere
    mass: 0.2201278043842999
    friction: 0.7533862739421502
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.7349134638175223
    onset: 0.5
    duration: 1.9430888120141359
    rise: 0.4870809351073392
    off_axis_deg: 7.910972685305104
    tremor: 0.025884572862268602
  - kind: pull
    direction: down
    magnitude: 2.657180176185608
    onset: 3.243088812014136
    duration: 1.7165245223802459
    rise: 0.4123093260962944
    off_axis_deg: 13.252004094352776
    tremor: 0.03520233503170491
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.759613334394381
    duration: 1.788894400422198
    rise: 0.48381555381045216
    off_axis_deg: 9.96211329656115
    tremor: 0.06833675387751885
  label: sequence
  faults: []
- name: sphere-sequence-front-twist
  object:
    shape: sphere
    mass: 0.0937582298025364
    friction: 1.060530964232387
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.9260909576327587
    onset: 0.5
    duration: 1.5694712066405372
    rise: 0.30106435747510085
    off_axis_deg: 11.433572808758576
    tremor: 0.0335806759389372
  - kind: torque
    axis: -pitch
    magnitude: 0.010146896717831673
    onset: 2.8694712066405375
    duration: 1.2693298716074397
    rise: 0.23986296254278436
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.938801078247977
    duration: 1.5162863649810465
    rise: 0.2620028931816247
    off_axis_deg: 19.016013271219304
    tremor: 0.041770075642115
  label: sequence
  faults: []
- name: sphere-sequence-front-bump
  object:
    shape: sphere
    mass: 0.3271937582238812
    friction: 0.5051464007639767
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.116451401490876
    onset: 0.5
    duration: 2.003938453601441
    rise: 0.6376364206271936
    off_axis_deg: 7.643231422107146
    tremor: 0.029156494413676074
  - kind: impulse
    direction: back
    magnitude: 8.933970156828652
    onset: 3.3039384536014413
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.123938453601442
    duration: 1.3997243702203945
    rise: 0.5406857866700768
    off_axis_deg: 17.544500196855054
    tremor: 0.03270533080587318
  label: sequence
  faults: []
- name: sphere-sequence-up-front
  object:
    shape: sphere
    mass: 0.3660967203687527
    friction: 1.391783331609017
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.4699626859275492
    onset: 0.5
    duration: 1.3405213302639858
    rise: 0.5404243197575294
    off_axis_deg: 15.575092718825434
    tremor: 0.061621264435984056
  - kind: pull
    direction: front
    magnitude: 3.955710487192044
    onset: 2.6405213302639856
    duration: 1.5921329810383786
    rise: 0.7142700235447581
    off_axis_deg: 2.7390227225008767
    tremor: 0.011757177050016186
  - kind: pull
    direction: back
    magnitude: 4.567041602158141
    onset: 5.032654311302364
    duration: 1.6431100110548282
    rise: 0.6109251766137069
    off_axis_deg: 2.3512135680124224
    tremor: 0.01884356887355179
  label: sequence
  faults: []
- name: sphere-sequence-up-down
  object:
    shape: sphere
    mass: 0.21005451324768448
    friction: 1.0699679116519207
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.732051337137068
    onset: 0.5
    duration: 1.3815701289556677
    rise: 0.44709815199861436
    off_axis_deg: 7.872878289980408
    tremor: 0.017914464203810095
  - kind: pull
    direction: down
    magnitude: 4.318200124151694
    onset: 2.6815701289556677
    duration: 1.9267009839457672
    rise: 0.7220107646503162
    off_axis_deg: 3.219164667033647
    tremor: 0.04460279015955
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.408271112901435
    duration: 1.3849172655382227
    rise: 0.42556408795434114
    off_axis_deg: 19.39993344186942
    tremor: 0.05909844958950934
  label: sequence
  faults: []
- name: sphere-sequence-up-twist
  object:
    shape: sphere
    mass: 0.4774367919050211
    friction: 0.7289290652870486
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.6153251981113965
    onset: 0.5
    duration: 1.4992483427926844
    rise: 0.5444846243425112
    off_axis_deg: 4.348260453881247
    tremor: 0.05323639080494787
  - kind: torque
    axis: yaw
    magnitude: 0.030392987269460728
    onset: 2.7992483427926844
    duration: 1.4224357967601662
    rise: 0.5326130184884812
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.410926941213439
    onset: 5.021684139552851
    duration: 1.3411888050828082
    rise: 0.387427720195632
    off_axis_deg: 7.131948420094803
    tremor: 0.012519247997235033
  label: sequence
  faults: []
- name: sphere-sequence-up-bump
  object:
    shape: sphere
    mass: 0.24519997530249998
    friction: 0.9934816774653936
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.9107855446055941
    onset: 0.5
    duration: 1.5130124966038605
    rise: 0.6440002004179226
    off_axis_deg: 17.99021394173295
    tremor: 0.05406069482245502
  - kind: impulse
    direction: down
    magnitude: 5.142071768814558
    onset: 2.8130124966038608
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.028830055742968
    onset: 3.633012496603861
    duration: 1.949579166096758
    rise: 0.5396893042532456
    off_axis_deg: 3.898665775802803
    tremor: 0.05350681799674541
  label: sequence
  faults: []
- name: sphere-sequence-down-front
  object:
    shape: sphere
    mass: 0.2351630245677802
    friction: 1.249434377477175
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.1918197712673089
    onset: 0.5
    duration: 1.5306574607735761
    rise: 0.24619326765755487
    off_axis_deg: 1.446553345210304
    tremor: 0.07537519321231445
  - kind: pull
    direction: front
    magnitude: 1.5260907484624027
    onset: 2.830657460773576
    duration: 1.817829533480432
    rise: 0.5056982073659565
    off_axis_deg: 5.175811782588891
    tremor: 0.018075251182317505
  - kind: pull
    direction: back
    magnitude: 3.1861682809836407
    onset: 5.448486994254008
    duration: 1.7353103102310314
    rise: 0.33125390137333666
    off_axis_deg: 12.742829083085406
    tremor: 0.03548452485864413
  label: sequence
  faults: []
- name: sphere-sequence-down-up
  object:
    shape: sphere
    mass: 0.4286410858652239
    friction: 1.333856620045055
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.7892338244474715
    onset: 0.5
    duration: 1.2510263567825146
    rise: 0.41668898777897423
    off_axis_deg: 1.030996180091961
    tremor: 0.0615643279768042
  - kind: pull
    direction: up
    magnitude: 1.2668854473918123
    onset: 2.551026356782515
    duration: 1.1769084320008907
    rise: 0.2520403876732116
    off_axis_deg: 6.136014366834985
    tremor: 0.0024470559598058373
  - kind: pull
    direction: back
    magnitude: 2.7653074681041367
    onset: 4.527934788783406
    duration: 1.3140869202581271
    rise: 0.3960628906745496
    off_axis_deg: 0.07050292282524628
    tremor: 0.027654103604114022
  label: sequence
  faults: []
- name: sphere-sequence-down-twist
  object:
    shape: sphere
    mass: 0.1301328487619671
    friction: 1.3409642990292028
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.146683437516522
    onset: 0.5
    duration: 1.5627957158539576
    rise: 0.7252701444895389
    off_axis_deg: 19.263240444156306
    tremor: 0.07803369496124019
  - kind: torque
    axis: -roll
    magnitude: 0.03300291049277591
    onset: 2.8627957158539576
    duration: 1.1294891980884292
    rise: 0.5006752033781756
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.792284913942387
    duration: 2.018552085111634
    rise: 0.6694906558157789
    off_axis_deg: 7.352311423339815
    tremor: 0.011249905001067298
  label: sequence
  faults: []
- name: sphere-sequence-down-bump
  object:
    shape: sphere
    mass: 0.09429419014166837
    friction: 0.5397814298337963
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.7937049384357073
    onset: 0.5
    duration: 1.7725297599585463
    rise: 0.4273525135754084
    off_axis_deg: 11.808710326445706
    tremor: 0.042598819250133035
  - kind: impulse
    direction: up
    magnitude: 3.4846481206270683
    onset: 3.072529759958546
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.1536888342837806
    onset: 3.8925297599585464
    duration: 1.2476456159476532
    rise: 0.3610270868584605
    off_axis_deg: 13.381605467083972
    tremor: 0.054100760672067746
  label: sequence
  faults: []
- name: sphere-sequence-twist-front
  object:
    shape: sphere
    mass: 0.15899899210654628
    friction: 1.0213068957784426
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.019303522557042756
    onset: 0.5
    duration: 0.9422360661951981
    rise: 0.3246925451197534
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 1.7484311356562405
    onset: 2.242236066195198
    duration: 2.0977165397120032
    rise: 0.6912725879284611
    off_axis_deg: 12.871207036327064
    tremor: 0.07585224438039684
  - kind: pull
    direction: back
    magnitude: 3.6274218184315186
    onset: 5.139952605907201
    duration: 1.9199578804666664
    rise: 0.6541375603187386
    off_axis_deg: 19.847292297300204
    tremor: 0.01936664813045198
  label: sequence
  faults: []
- name: sphere-sequence-twist-up
  object:
    shape: sphere
    mass: 0.31027069798240725
    friction: 1.323919823878689
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.010343620165573273
    onset: 0.5
    duration: 1.3695613851477466
    rise: 0.4404082065811773
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 3.9986148245710997
    onset: 2.6695613851477464
    duration: 1.7328011031390869
    rise: 0.5767689489113789
    off_axis_deg: 1.622157978954688
    tremor: 0.0048913931642412135
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.202362488286833
    duration: 1.4041324649782743
    rise: 0.4284845453232983
    off_axis_deg: 6.728394209468154
    tremor: 0.029063563069349554
  label: sequence
  faults: []
- name: sphere-sequence-twist-down
  object:
    shape: sphere
    mass: 0.05151677994312353
    friction: 1.4800067888919928
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.031988771510010006
    onset: 0.5
    duration: 0.9693422599048427
    rise: 0.2394025366580666
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 3.1125060121563886
    onset: 2.2693422599048425
    duration: 1.269059185253936
    rise: 0.4041972555249268
    off_axis_deg: 15.495858474069346
    tremor: 0.008489330524403479
  - kind: pull
    direction: back
    magnitude: 2.1715006904694008
    onset: 4.3384014451587785
    duration: 2.048991227718444
    rise: 0.7700219233694363
    off_axis_deg: 5.323850397286353
    tremor: 0.06207245149471969
  label: sequence
  faults: []
- name: sphere-sequence-twist-bump
  object:
    shape: sphere
    mass: 0.19227910121432618
    friction: 1.486231746911646
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.02452530746007967
    onset: 0.5
    duration: 1.3635039914328533
    rise: 0.23785285300440512
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: impulse
    direction: right
    magnitude: 7.062338707273621
    onset: 2.6635039914328535
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.483503991432854
    duration: 1.8835722634771825
    rise: 0.4544641954322144
    off_axis_deg: 8.555112540716257
    tremor: 0.0013805482076682907
  label: sequence
  faults: []
- name: sphere-sequence-bump-front
  object:
    shape: sphere
    mass: 0.19148777222147345
    friction: 0.9624136909233547
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 8.43089766998067
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 4.670064025038304
    onset: 1.32
    duration: 1.9197541246890606
    rise: 0.557195431240793
    off_axis_deg: 16.396333935858756
    tremor: 0.021974526179752117
  - kind: pull
    direction: back
    magnitude: 4.249020953890463
    onset: 4.03975412468906
    duration: 1.879985472860372
    rise: 0.5239317055870929
    off_axis_deg: 5.509601476418529
    tremor: 0.07953256688997674
  label: sequence
  faults: []
- name: sphere-sequence-bump-up
  object:
    shape: sphere
    mass: 0.4092601881397278
    friction: 0.5462555387092639
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 3.854308416754708
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 4.514878515510365
    onset: 1.32
    duration: 1.711653988021229
    rise: 0.5550265748416079
    off_axis_deg: 1.4039925456485425
    tremor: 0.03993928089410938
  - kind: pull
    direction: back
    magnitude: 4.9459195459024965
    onset: 3.8316539880212286
    duration: 1.9544541583083763
    rise: 0.5013560567234945
    off_axis_deg: 12.746802772319972
    tremor: 0.0043022478497211835
  label: sequence
  faults: []
- name: sphere-sequence-bump-down
  object:
    shape: sphere
    mass: 0.08341677704918285
    friction: 0.63706585679731
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 9.864691974230302
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 3.0776242968851593
    onset: 1.32
    duration: 1.5235652422767418
    rise: 0.6412133714444197
    off_axis_deg: 5.737554723135316
    tremor: 0.04230123987168527
  - kind: pull
    direction: back
    magnitude: 4.320940296308747
    onset: 3.6435652422767415
    duration: 1.3053959028684323
    rise: 0.42670637349069995
    off_axis_deg: 9.896601861828238
    tremor: 0.020262451999188347
  label: sequence
  faults: []
- name: sphere-sequence-bump-twist
  object:
    shape: sphere
    mass: 0.07569625023947917
    friction: 1.3281414251519785
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 3.449427962558182
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: torque
    axis: pitch
    magnitude: 0.030240342065409667
    onset: 1.32
    duration: 1.4021124153530242
    rise: 0.3709996262212839
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.951206919928385
    onset: 3.522112415353024
    duration: 1.844616503986026
    rise: 0.5451997129712917
    off_axis_deg: 9.669319118418567
    tremor: 0.04939769928817661
  label: sequence
  faults: []
