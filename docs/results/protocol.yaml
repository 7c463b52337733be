seed: 102
trials:
- name: cube-back-0
  object:
    shape: cube
    mass: 0.12199601525193665
    friction: 1.0859435148402272
  sensor_noise: 1.7357551657742696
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
    magnitude: 3.7395980861852083
    onset: 0.5
    duration: 1.503075054270366
    rise: 0.37835614205617774
    off_axis_deg: 17.827148597447746
    tremor: 0.045189860962380646
  label: back
  faults: []
- name: cube-back-1
  object:
    shape: cube
    mass: 0.4969363962240016
    friction: 0.7425215600649063
  sensor_noise: 0.6639443906590041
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
    magnitude: 4.116857996990301
    onset: 0.5
    duration: 1.5850867102255344
    rise: 0.4073299526833517
    off_axis_deg: 18.48510901190227
    tremor: 0.07954924733750264
  label: back
  faults: []
- name: cube-back-2
  object:
    shape: cube
    mass: 0.4650100600095005
    friction: 0.6623095721330464
  sensor_noise: 1.3851066701647357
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
    magnitude: 4.675865255550926
    onset: 0.5
    duration: 1.537873139197385
    rise: 0.6353858450383931
    off_axis_deg: 12.252304923386232
    tremor: 0.004328415874868696
  label: back
  faults: []
- name: cube-back-3
  object:
    shape: cube
    mass: 0.3844007345464849
    friction: 1.072959479559088
  sensor_noise: 0.6899269575324467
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
    magnitude: 3.0978791325652724
    onset: 0.5
    duration: 1.414014188895359
    rise: 0.2682066804917698
    off_axis_deg: 10.766971788330409
    tremor: 0.0781667634281015
  label: back
  faults: []
- name: cube-back-4
  object:
    shape: cube
    mass: 0.4903870045165709
    friction: 0.7956514637277872
  sensor_noise: 0.6122510524898069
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
    magnitude: 4.254021417812177
    onset: 0.5
    duration: 1.3598294270871394
    rise: 0.3751407350318344
    off_axis_deg: 2.845392022242348
    tremor: 0.04831230975405273
  label: back
  faults: []
- name: cube-back-5
  object:
    shape: cube
    mass: 0.3608665999653801
    friction: 0.6738645809171189
  sensor_noise: 0.587093238796533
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
    magnitude: 1.9453716885677417
    onset: 0.5
    duration: 1.3511964978901723
    rise: 0.2982752000614181
    off_axis_deg: 11.249326662237626
    tremor: 0.07306168937972275
  label: back
  faults: []
- name: cube-back-6
  object:
    shape: cube
    mass: 0.20716149379800308
    friction: 1.134176499249196
  sensor_noise: 1.494340948297981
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
    magnitude: 3.2164709174899606
    onset: 0.5
    duration: 1.8575493902235627
    rise: 0.3696246702986255
    off_axis_deg: 19.935919748920202
    tremor: 0.033972423066846336
  label: back
  faults: []
- name: cube-back-7
  object:
    shape: cube
    mass: 0.420913527610679
    friction: 0.8341387521861736
  sensor_noise: 1.7048248996463435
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
    magnitude: 4.115555339611216
    onset: 0.5
    duration: 1.2814310525753563
    rise: 0.42668903212402237
    off_axis_deg: 4.003657416249428
    tremor: 0.05027915788561169
  label: back
  faults: []
- name: cube-back-8
  object:
    shape: cube
    mass: 0.14801098141891927
    friction: 0.7984678147076151
  sensor_noise: 1.5134537335221636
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
    magnitude: 2.274849097458423
    onset: 0.5
    duration: 1.7511290786542268
    rise: 0.37706558472210605
    off_axis_deg: 2.3546155656851186
    tremor: 0.0031209071715669
  label: back
  faults: []
- name: cube-back-9
  object:
    shape: cube
    mass: 0.42370663983337625
    friction: 1.4014213604366308
  sensor_noise: 1.515190083685645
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
    magnitude: 4.564692803853035
    onset: 0.5
    duration: 1.7475857013446563
    rise: 0.5760710193459035
    off_axis_deg: 2.2937776955790867
    tremor: 0.03005000773780634
  label: back
  faults: []
- name: cube-back-10
  object:
    shape: cube
    mass: 0.2483228195138364
    friction: 1.3506350650501824
  sensor_noise: 1.4164896116204488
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
    magnitude: 3.6358889458517907
    onset: 0.5
    duration: 1.6280016467172473
    rise: 0.2390692578254086
    off_axis_deg: 1.662888651598724
    tremor: 0.07343225711656158
  label: back
  faults: []
- name: cube-back-11
  object:
    shape: cube
    mass: 0.07879027766701055
    friction: 1.1924699502533762
  sensor_noise: 1.0501208294658486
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
    magnitude: 1.7019717341622655
    onset: 0.5
    duration: 1.423158581737824
    rise: 0.5020512198396196
    off_axis_deg: 5.676876569266758
    tremor: 0.06383348006112528
  label: back
  faults: []
- name: cube-back-12
  object:
    shape: cube
    mass: 0.4263151224621999
    friction: 1.291290072338617
  sensor_noise: 1.0050115356918257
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
    magnitude: 2.784855991978427
    onset: 0.5
    duration: 1.3137911227227037
    rise: 0.40434413045028106
    off_axis_deg: 7.738576216728637
    tremor: 0.04381313415793688
  label: back
  faults: []
- name: cube-back-13
  object:
    shape: cube
    mass: 0.18211819127605167
    friction: 0.6662842555430943
  sensor_noise: 0.632092952855635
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
    magnitude: 3.1184081549018425
    onset: 0.5
    duration: 1.4866878359709108
    rise: 0.4722912974200562
    off_axis_deg: 0.16812351212183385
    tremor: 0.037740268748009516
  label: back
  faults: []
- name: cube-back-14
  object:
    shape: cube
    mass: 0.479251194687733
    friction: 1.079256710553713
  sensor_noise: 1.218524412092762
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
    magnitude: 2.3226426887330702
    onset: 0.5
    duration: 1.687224378078494
    rise: 0.47240473282242573
    off_axis_deg: 3.8372546796104734
    tremor: 0.07139744463080364
  label: back
  faults: []
- name: cube-back-15
  object:
    shape: cube
    mass: 0.25420532399667367
    friction: 1.1660164126347832
  sensor_noise: 0.5953440965489452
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
    magnitude: 1.604021289894086
    onset: 0.5
    duration: 1.3498847146275288
    rise: 0.41978675279044336
    off_axis_deg: 12.809682239051504
    tremor: 0.0526888997777324
  label: back
  faults: []
- name: cube-back-16
  object:
    shape: cube
    mass: 0.33485006560546926
    friction: 0.8272826445345902
  sensor_noise: 1.782280961382707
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
    magnitude: 3.387039816004846
    onset: 0.5
    duration: 1.7301704329109744
    rise: 0.6675340423269163
    off_axis_deg: 14.761896366315685
    tremor: 0.021295467872090468
  label: back
  faults: []
- name: cube-back-17
  object:
    shape: cube
    mass: 0.15543457706063096
    friction: 0.5293153088705042
  sensor_noise: 1.613781648478108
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
    magnitude: 2.3297854579792787
    onset: 0.5
    duration: 1.4330026060524363
    rise: 0.2965261210298152
    off_axis_deg: 9.53300374417326
    tremor: 0.06401763791761758
  label: back
  faults: []
- name: cube-back-18
  object:
    shape: cube
    mass: 0.10968108611154814
    friction: 1.123400095159091
  sensor_noise: 1.283057782504451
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
    magnitude: 2.242698162597901
    onset: 0.5
    duration: 1.409327072340146
    rise: 0.3346123505214576
    off_axis_deg: 2.406804057990186
    tremor: 0.004015109745873629
  label: back
  faults: []
- name: cube-back-19
  object:
    shape: cube
    mass: 0.11985540025138325
    friction: 0.9015904950074008
  sensor_noise: 1.783569542227784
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
    magnitude: 4.281117378441531
    onset: 0.5
    duration: 1.7932924223549553
    rise: 0.3774766771478708
    off_axis_deg: 4.506299956152908
    tremor: 0.06579350496172615
  label: back
  faults: []
- name: cube-back-20
  object:
    shape: cube
    mass: 0.26036637590954564
    friction: 1.0196344249961817
  sensor_noise: 1.6669328875535319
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
    magnitude: 3.560985817781125
    onset: 0.5
    duration: 1.3957205203315035
    rise: 0.49344660603846024
    off_axis_deg: 1.2505011704375502
    tremor: 0.06751488089369719
  label: back
  faults: []
- name: cube-back-21
  object:
    shape: cube
    mass: 0.2881420437730928
    friction: 0.5500793613892333
  sensor_noise: 1.6394176200197983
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
    magnitude: 2.0147724751064255
    onset: 0.5
    duration: 1.947967214971131
    rise: 0.6554965071932104
    off_axis_deg: 19.200717754483353
    tremor: 0.046825083077580675
  label: back
  faults: []
- name: cube-back-22
  object:
    shape: cube
    mass: 0.44414660787786686
    friction: 0.6090063600760066
  sensor_noise: 0.6355867614965647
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
    magnitude: 1.5259075242036961
    onset: 0.5
    duration: 1.9149547285190986
    rise: 0.4194560369434246
    off_axis_deg: 3.378609053181376
    tremor: 0.039673106375677995
  label: back
  faults: []
- name: cube-back-23
  object:
    shape: cube
    mass: 0.0838185237564402
    friction: 0.5425855570996742
  sensor_noise: 1.6322833842950588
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
    magnitude: 2.561632473355921
    onset: 0.5
    duration: 1.980720693071571
    rise: 0.6001346605439348
    off_axis_deg: 14.561099428097572
    tremor: 0.041867164051009424
  label: back
  faults: []
- name: cube-front-0
  object:
    shape: cube
    mass: 0.39627592427162417
    friction: 1.1211892404909483
  sensor_noise: 0.6247451266078639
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
    magnitude: 3.142609762985222
    onset: 0.5
    duration: 1.3629691324100235
    rise: 0.3503318202009748
    off_axis_deg: 11.183122299917638
    tremor: 0.05312854590286437
  label: front
  faults: []
- name: cube-front-1
  object:
    shape: cube
    mass: 0.1876722738691633
    friction: 1.0935493605161501
  sensor_noise: 0.9278057766257837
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
    magnitude: 1.046485791778169
    onset: 0.5
    duration: 2.0849251651761675
    rise: 0.6069545851106644
    off_axis_deg: 10.671349435430512
    tremor: 0.030136117607979324
  label: front
  faults: []
- name: cube-front-2
  object:
    shape: cube
    mass: 0.24725476435513843
    friction: 0.6654034247707816
  sensor_noise: 1.8785962074459666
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
    magnitude: 2.9826589051115846
    onset: 0.5
    duration: 1.3754452774783792
    rise: 0.4898728847141243
    off_axis_deg: 9.989685134373548
    tremor: 0.021724062963033718
  label: front
  faults: []
- name: cube-front-3
  object:
    shape: cube
    mass: 0.252150028276097
    friction: 1.2027645395052193
  sensor_noise: 1.5771137226475398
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
    magnitude: 2.965845063921318
    onset: 0.5
    duration: 1.7672044906015936
    rise: 0.34969152220108934
    off_axis_deg: 11.829392958460012
    tremor: 0.021184690984197924
  label: front
  faults: []
- name: cube-front-4
  object:
    shape: cube
    mass: 0.12240630541750762
    friction: 0.671103325090536
  sensor_noise: 1.0237542304791005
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
    magnitude: 4.1433119625883705
    onset: 0.5
    duration: 1.762171120970491
    rise: 0.29646712842068507
    off_axis_deg: 19.85736377040793
    tremor: 0.05613831364297793
  label: front
  faults: []
- name: cube-front-5
  object:
    shape: cube
    mass: 0.2772322358312951
    friction: 1.3009713251299702
  sensor_noise: 1.1584115263931671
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
    magnitude: 4.879331481925755
    onset: 0.5
    duration: 1.0915973117984266
    rise: 0.22156455914366224
    off_axis_deg: 1.0285766013175168
    tremor: 0.06065601746910347
  label: front
  faults: []
- name: cube-front-6
  object:
    shape: cube
    mass: 0.2943740114858071
    friction: 1.1328998009703404
  sensor_noise: 1.459109907636034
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
    magnitude: 1.284426114151365
    onset: 0.5
    duration: 1.6408848115606613
    rise: 0.4660023378516566
    off_axis_deg: 19.68197906213986
    tremor: 0.04253215743567377
  label: front
  faults: []
- name: cube-front-7
  object:
    shape: cube
    mass: 0.44176930456405483
    friction: 1.3831677063508563
  sensor_noise: 1.5422783275238563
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
    magnitude: 4.750171342118422
    onset: 0.5
    duration: 1.6900364461316595
    rise: 0.32245195566008
    off_axis_deg: 15.848565835622848
    tremor: 0.005887133378480512
  label: front
  faults: []
- name: cube-front-8
  object:
    shape: cube
    mass: 0.44315015291524107
    friction: 1.1320659756388758
  sensor_noise: 1.40962760426926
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
    magnitude: 4.139632861648959
    onset: 0.5
    duration: 1.5840427522487146
    rise: 0.25758289417941693
    off_axis_deg: 5.3163735039939874
    tremor: 0.011139923224752346
  label: front
  faults: []
- name: cube-front-9
  object:
    shape: cube
    mass: 0.35786960161877446
    friction: 0.6949279861175276
  sensor_noise: 1.12913733305224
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
    magnitude: 2.9797449455654137
    onset: 0.5
    duration: 1.9827550413131811
    rise: 0.6419790574747883
    off_axis_deg: 3.410584561159389
    tremor: 0.06826708066739637
  label: front
  faults: []
- name: cube-front-10
  object:
    shape: cube
    mass: 0.3014397818976301
    friction: 1.0368057682953555
  sensor_noise: 0.6668624615676161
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
    magnitude: 2.591092760114766
    onset: 0.5
    duration: 1.972598266016332
    rise: 0.5347752383972004
    off_axis_deg: 2.8850684226471213
    tremor: 0.04371317885957985
  label: front
  faults: []
- name: cube-front-11
  object:
    shape: cube
    mass: 0.25740136264031155
    friction: 1.4486673020474727
  sensor_noise: 1.796430277554361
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
    magnitude: 4.456011919587454
    onset: 0.5
    duration: 1.687475513693982
    rise: 0.493154568174174
    off_axis_deg: 2.3649058529696054
    tremor: 0.007819366652639933
  label: front
  faults: []
- name: cube-front-12
  object:
    shape: cube
    mass: 0.2317824409516011
    friction: 1.4237521208628021
  sensor_noise: 1.6349118565963612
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
    magnitude: 4.807069139452843
    onset: 0.5
    duration: 2.062265666843718
    rise: 0.7406336301425203
    off_axis_deg: 7.937379333330523
    tremor: 0.021095104339668297
  label: front
  faults: []
- name: cube-front-13
  object:
    shape: cube
    mass: 0.4005753095710295
    friction: 1.3004216935589739
  sensor_noise: 1.9330897688296664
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
    magnitude: 4.4907300376636545
    onset: 0.5
    duration: 1.5705412909214713
    rise: 0.580900117473636
    off_axis_deg: 5.614512224615678
    tremor: 0.036486937718868705
  label: front
  faults: []
- name: cube-front-14
  object:
    shape: cube
    mass: 0.11803861570612478
    friction: 1.352115594126253
  sensor_noise: 1.7176403724555576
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
    magnitude: 1.6977342676172071
    onset: 0.5
    duration: 2.0029413667188756
    rise: 0.7439698317768086
    off_axis_deg: 0.5453820620640415
    tremor: 0.008189010018515921
  label: front
  faults: []
- name: cube-front-15
  object:
    shape: cube
    mass: 0.291124682441738
    friction: 1.2122682732820202
  sensor_noise: 1.479351506883688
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
    magnitude: 2.3101279650317568
    onset: 0.5
    duration: 1.4166943823343248
    rise: 0.2678687808434382
    off_axis_deg: 0.18370931027545057
    tremor: 0.04674236945083233
  label: front
  faults: []
- name: cube-front-16
  object:
    shape: cube
    mass: 0.2744243911465699
    friction: 1.0555704884370565
  sensor_noise: 1.9941520200507117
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
    magnitude: 4.864019554019853
    onset: 0.5
    duration: 1.6808919858064644
    rise: 0.47196024529362857
    off_axis_deg: 9.091966497767814
    tremor: 0.015938504042307313
  label: front
  faults: []
- name: cube-front-17
  object:
    shape: cube
    mass: 0.418571130709352
    friction: 0.8165480729835243
  sensor_noise: 0.9182169416078643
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
    magnitude: 3.0353195293317743
    onset: 0.5
    duration: 1.4821376815886063
    rise: 0.4263325779823446
    off_axis_deg: 15.6652637219724
    tremor: 0.017262236059064903
  label: front
  faults: []
- name: cube-front-18
  object:
    shape: cube
    mass: 0.15359319761092904
    friction: 1.1207465362868572
  sensor_noise: 0.5323249309755781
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
    magnitude: 4.321458373123786
    onset: 0.5
    duration: 1.8695325925919788
    rise: 0.41369886724922744
    off_axis_deg: 13.416004214645987
    tremor: 0.015359946149437809
  label: front
  faults: []
- name: cube-front-19
  object:
    shape: cube
    mass: 0.21101575329376837
    friction: 0.9246573647299063
  sensor_noise: 1.7783638075498578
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
    magnitude: 3.984669469515015
    onset: 0.5
    duration: 1.453936269403088
    rise: 0.34983421935358927
    off_axis_deg: 14.299249839226487
    tremor: 0.05355506103170875
  label: front
  faults: []
- name: cube-front-20
  object:
    shape: cube
    mass: 0.45164742442392475
    friction: 1.1770388841626294
  sensor_noise: 0.876313528479012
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
    magnitude: 2.6616100155809903
    onset: 0.5
    duration: 1.3824164183765617
    rise: 0.4588466960259808
    off_axis_deg: 18.12610783850402
    tremor: 0.016034370132403185
  label: front
  faults: []
- name: cube-front-21
  object:
    shape: cube
    mass: 0.18641925072157556
    friction: 1.4743040854311718
  sensor_noise: 1.4802852537493782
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
    magnitude: 1.0429288509286745
    onset: 0.5
    duration: 1.9614908915984715
    rise: 0.7030314334421142
    off_axis_deg: 8.037464626575453
    tremor: 0.07668620542341324
  label: front
  faults: []
- name: cube-front-22
  object:
    shape: cube
    mass: 0.4437392346249688
    friction: 1.1232154221170931
  sensor_noise: 1.9109130307302225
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
    magnitude: 1.4122097149224437
    onset: 0.5
    duration: 1.8632938944391202
    rise: 0.647146114387368
    off_axis_deg: 18.997740709338036
    tremor: 0.011152437800022516
  label: front
  faults: []
- name: cube-front-23
  object:
    shape: cube
    mass: 0.32348566350023367
    friction: 0.5709714078882093
  sensor_noise: 1.1351822438645847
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
    magnitude: 2.7415615665077833
    onset: 0.5
    duration: 2.1083864550489793
    rise: 0.6449578821790294
    off_axis_deg: 6.463574826445207
    tremor: 0.06484618123888419
  label: front
  faults: []
- name: cube-up-0
  object:
    shape: cube
    mass: 0.06356806194917505
    friction: 0.8773549987395471
  sensor_noise: 1.8365546942264952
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
    magnitude: 4.062557566520706
    onset: 0.5
    duration: 1.7207263665969335
    rise: 0.628590504069017
    off_axis_deg: 11.888514525309478
    tremor: 0.05399658812560256
  label: up
  faults: []
- name: cube-up-1
  object:
    shape: cube
    mass: 0.2514521169745644
    friction: 1.1108577936263706
  sensor_noise: 1.321715244182743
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
    magnitude: 3.0873222584308158
    onset: 0.5
    duration: 1.6222468053353696
    rise: 0.43445162416628025
    off_axis_deg: 12.24949629830916
    tremor: 0.058310771382584864
  label: up
  faults: []
- name: cube-up-2
  object:
    shape: cube
    mass: 0.3630715283274847
    friction: 1.4013218807161953
  sensor_noise: 1.948979714763022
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
    magnitude: 3.8178179125663956
    onset: 0.5
    duration: 1.6013599601270316
    rise: 0.20541844861327785
    off_axis_deg: 11.437322248478203
    tremor: 0.011536722244186946
  label: up
  faults: []
- name: cube-up-3
  object:
    shape: cube
    mass: 0.48530425844283
    friction: 1.265117302686674
  sensor_noise: 0.9683158535325767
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
    magnitude: 1.313695041574586
    onset: 0.5
    duration: 1.40466763602618
    rise: 0.38200377016553877
    off_axis_deg: 9.22415503621983
    tremor: 0.021684399676708405
  label: up
  faults: []
- name: cube-up-4
  object:
    shape: cube
    mass: 0.08811654934051179
    friction: 0.7090550499297269
  sensor_noise: 0.5741108257766406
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
    magnitude: 3.43519697346089
    onset: 0.5
    duration: 1.8292060957016012
    rise: 0.4371107518905373
    off_axis_deg: 16.87666967672595
    tremor: 0.027349135361294314
  label: up
  faults: []
- name: cube-up-5
  object:
    shape: cube
    mass: 0.313653278466157
    friction: 1.1394692965956157
  sensor_noise: 0.7242739382924643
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
    magnitude: 2.807313219386731
    onset: 0.5
    duration: 1.7749313277094592
    rise: 0.5817690249434455
    off_axis_deg: 17.82364144274572
    tremor: 0.02131739269330102
  label: up
  faults: []
- name: cube-up-6
  object:
    shape: cube
    mass: 0.0903278191966671
    friction: 0.9781561117982058
  sensor_noise: 0.5864265885174138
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
    magnitude: 4.3431051121690105
    onset: 0.5
    duration: 1.7122664341085616
    rise: 0.7751425351608716
    off_axis_deg: 9.274501385754947
    tremor: 0.07426859827930989
  label: up
  faults: []
- name: cube-up-7
  object:
    shape: cube
    mass: 0.05957462212183312
    friction: 1.250585079186202
  sensor_noise: 1.1252819599819328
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
    magnitude: 4.5246729135224975
    onset: 0.5
    duration: 1.546319846028121
    rise: 0.27927550644772403
    off_axis_deg: 8.071467957287643
    tremor: 0.016511297213339084
  label: up
  faults: []
- name: cube-up-8
  object:
    shape: cube
    mass: 0.44941599316536307
    friction: 0.6508628658239176
  sensor_noise: 1.4287796197074019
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
    magnitude: 2.3079747777041555
    onset: 0.5
    duration: 2.0562069338662115
    rise: 0.5793597514612446
    off_axis_deg: 19.424851084930797
    tremor: 0.06515546508837342
  label: up
  faults: []
- name: cube-up-9
  object:
    shape: cube
    mass: 0.14195772974697984
    friction: 1.4944143877913274
  sensor_noise: 1.864757861806642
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
    magnitude: 4.529128256826207
    onset: 0.5
    duration: 1.9607991423129185
    rise: 0.7747998324600458
    off_axis_deg: 2.0739256222911373
    tremor: 0.0317632495767492
  label: up
  faults: []
- name: cube-up-10
  object:
    shape: cube
    mass: 0.2468329909489046
    friction: 1.0605315571673626
  sensor_noise: 1.6556477428145913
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
    magnitude: 2.391932916101436
    onset: 0.5
    duration: 1.9992914850761863
    rise: 0.6585041363917465
    off_axis_deg: 3.9888735580815338
    tremor: 0.03576927559691982
  label: up
  faults: []
- name: cube-up-11
  object:
    shape: cube
    mass: 0.42041005452679137
    friction: 1.1573184467974758
  sensor_noise: 0.5496715221398147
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
    magnitude: 4.20091135955335
    onset: 0.5
    duration: 1.892897168881134
    rise: 0.7508192959824855
    off_axis_deg: 8.757183543048466
    tremor: 0.05753772351279333
  label: up
  faults: []
- name: cube-up-12
  object:
    shape: cube
    mass: 0.07351841554780127
    friction: 0.8859919258501721
  sensor_noise: 1.0749407242393383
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
    magnitude: 1.9804465310782553
    onset: 0.5
    duration: 1.622405866766657
    rise: 0.7379321740814841
    off_axis_deg: 11.630284699354569
    tremor: 0.028020992681107373
  label: up
  faults: []
- name: cube-up-13
  object:
    shape: cube
    mass: 0.10287115673544532
    friction: 1.0735462217247407
  sensor_noise: 1.285898459467702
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
    magnitude: 3.8148475193678397
    onset: 0.5
    duration: 1.841193932641719
    rise: 0.5605867404153174
    off_axis_deg: 16.96200009721607
    tremor: 0.021569125855328483
  label: up
  faults: []
- name: cube-up-14
  object:
    shape: cube
    mass: 0.11954232983461192
    friction: 0.966276076520847
  sensor_noise: 0.8260529649732715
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
    magnitude: 3.6414189414022404
    onset: 0.5
    duration: 1.2920341354884068
    rise: 0.34766875504822514
    off_axis_deg: 17.221325185193244
    tremor: 0.044648488672138616
  label: up
  faults: []
- name: cube-up-15
  object:
    shape: cube
    mass: 0.3743310719997155
    friction: 1.0062563656844807
  sensor_noise: 1.9548761844132074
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
    magnitude: 4.263134698191363
    onset: 0.5
    duration: 1.921149087246547
    rise: 0.5536190874879322
    off_axis_deg: 6.7052945719625185
    tremor: 0.014489292588570733
  label: up
  faults: []
- name: cube-up-16
  object:
    shape: cube
    mass: 0.2839451823475923
    friction: 0.9655718843009876
  sensor_noise: 1.6769949787103093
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
    magnitude: 3.0699610380520053
    onset: 0.5
    duration: 1.2981688082235008
    rise: 0.418479030807103
    off_axis_deg: 7.243398959850042
    tremor: 0.022382125927588863
  label: up
  faults: []
- name: cube-up-17
  object:
    shape: cube
    mass: 0.20900269976054509
    friction: 1.4502148281245242
  sensor_noise: 1.7231856482081906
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
    magnitude: 2.59131586735555
    onset: 0.5
    duration: 1.4634455706017417
    rise: 0.4816846380255845
    off_axis_deg: 8.364283537934782
    tremor: 0.07747471443693431
  label: up
  faults: []
- name: cube-up-18
  object:
    shape: cube
    mass: 0.1410873149672079
    friction: 1.334078671105186
  sensor_noise: 1.4040088761792604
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
    magnitude: 3.955208743369218
    onset: 0.5
    duration: 1.6963517619263915
    rise: 0.7544210602026891
    off_axis_deg: 19.237875278746795
    tremor: 0.07556043147120903
  label: up
  faults: []
- name: cube-up-19
  object:
    shape: cube
    mass: 0.10261670880237557
    friction: 0.8532706003703078
  sensor_noise: 0.64636005430597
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
    magnitude: 4.601352138629243
    onset: 0.5
    duration: 1.8336353478349279
    rise: 0.5005815272212384
    off_axis_deg: 13.328688194845986
    tremor: 0.03634374112840665
  label: up
  faults: []
- name: cube-up-20
  object:
    shape: cube
    mass: 0.1205215348851465
    friction: 0.6319596060630897
  sensor_noise: 1.2925293907398654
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
    magnitude: 4.217596210503848
    onset: 0.5
    duration: 1.729433114286835
    rise: 0.40772321598757233
    off_axis_deg: 14.848784649866074
    tremor: 0.01512166137881228
  label: up
  faults: []
- name: cube-up-21
  object:
    shape: cube
    mass: 0.337333784701978
    friction: 1.1582183421576924
  sensor_noise: 1.5032407278370186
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
    magnitude: 3.314024492733983
    onset: 0.5
    duration: 1.8150300432112876
    rise: 0.5136634251193923
    off_axis_deg: 19.54325856579053
    tremor: 0.0020605679090779107
  label: up
  faults: []
- name: cube-up-22
  object:
    shape: cube
    mass: 0.16053883289632986
    friction: 1.2948012986495177
  sensor_noise: 1.3672454781424295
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
    magnitude: 1.9404291533379099
    onset: 0.5
    duration: 1.5987302386562945
    rise: 0.30486120603612976
    off_axis_deg: 8.288711752496532
    tremor: 0.06199536901273357
  label: up
  faults: []
- name: cube-up-23
  object:
    shape: cube
    mass: 0.47948119689837293
    friction: 0.8856260708847861
  sensor_noise: 1.743104815338514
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
    magnitude: 4.093664087968656
    onset: 0.5
    duration: 1.546384426491439
    rise: 0.47143399032847705
    off_axis_deg: 2.6191063253827607
    tremor: 0.02491768439509065
  label: up
  faults: []
- name: cube-down-0
  object:
    shape: cube
    mass: 0.34246748341658473
    friction: 1.4553680121797052
  sensor_noise: 0.9852632867687071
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
    magnitude: 4.692447311187349
    onset: 0.5
    duration: 1.8027237708168116
    rise: 0.509155170323686
    off_axis_deg: 5.356745473101823
    tremor: 0.04926093845209495
  label: down
  faults: []
- name: cube-down-1
  object:
    shape: cube
    mass: 0.22815885147902115
    friction: 0.5812256790731523
  sensor_noise: 1.165657142380479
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
    magnitude: 3.663589835245789
    onset: 0.5
    duration: 2.026934460141686
    rise: 0.7888329361121869
    off_axis_deg: 11.85743342791415
    tremor: 0.07081507135199792
  label: down
  faults: []
- name: cube-down-2
  object:
    shape: cube
    mass: 0.23771405331921286
    friction: 0.5416723180086531
  sensor_noise: 1.0712094587862369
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
    magnitude: 3.1361990913324993
    onset: 0.5
    duration: 1.6395587291188285
    rise: 0.20965495976619902
    off_axis_deg: 7.34009843222478
    tremor: 0.038308280785351034
  label: down
  faults: []
- name: cube-down-3
  object:
    shape: cube
    mass: 0.41708933398192016
    friction: 1.2733578050190508
  sensor_noise: 0.8831234481323442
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
    magnitude: 3.8538729334070903
    onset: 0.5
    duration: 1.6820935369934233
    rise: 0.7881396824114029
    off_axis_deg: 3.34095926378684
    tremor: 0.01627080668892531
  label: down
  faults: []
- name: cube-down-4
  object:
    shape: cube
    mass: 0.48107694299797316
    friction: 1.2593946224735881
  sensor_noise: 1.9543475438501277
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
    magnitude: 3.086976397591086
    onset: 0.5
    duration: 2.108987586944938
    rise: 0.708017272673253
    off_axis_deg: 5.612060845518969
    tremor: 0.05202674373222884
  label: down
  faults: []
- name: cube-down-5
  object:
    shape: cube
    mass: 0.35379928912779557
    friction: 1.2813814569768904
  sensor_noise: 1.7791008509517166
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
    magnitude: 1.4581342708266423
    onset: 0.5
    duration: 1.5616964064366146
    rise: 0.7499607460614355
    off_axis_deg: 8.671061850356184
    tremor: 0.06028695629912363
  label: down
  faults: []
- name: cube-down-6
  object:
    shape: cube
    mass: 0.21322559787168754
    friction: 1.4738142858755354
  sensor_noise: 1.937764153547739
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
    magnitude: 4.47666366428294
    onset: 0.5
    duration: 1.8602748356330185
    rise: 0.5590340961159834
    off_axis_deg: 6.051928253557392
    tremor: 0.06390493750364538
  label: down
  faults: []
- name: cube-down-7
  object:
    shape: cube
    mass: 0.37594372954505995
    friction: 1.3336984260478086
  sensor_noise: 0.6274367645063249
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
    magnitude: 2.9800887930845734
    onset: 0.5
    duration: 1.7025966762905682
    rise: 0.3700970738686843
    off_axis_deg: 19.059602424552054
    tremor: 0.0016631164021517098
  label: down
  faults: []
- name: cube-down-8
  object:
    shape: cube
    mass: 0.12963102905257534
    friction: 0.991796839561385
  sensor_noise: 1.0481241513962911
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
    magnitude: 2.8138327652769695
    onset: 0.5
    duration: 1.544672750179168
    rise: 0.3779836278450417
    off_axis_deg: 16.067677206787636
    tremor: 0.0600381036061456
  label: down
  faults: []
- name: cube-down-9
  object:
    shape: cube
    mass: 0.26902779792591347
    friction: 0.818188941955288
  sensor_noise: 1.22736371747624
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
    magnitude: 4.479518790427289
    onset: 0.5
    duration: 1.6453206664968885
    rise: 0.6166744693548953
    off_axis_deg: 5.103956017134648
    tremor: 0.007655090070527928
  label: down
  faults: []
- name: cube-down-10
  object:
    shape: cube
    mass: 0.0841477507603722
    friction: 1.0312218420553223
  sensor_noise: 0.8121090166301097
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
    magnitude: 3.031187901482875
    onset: 0.5
    duration: 2.102723052705609
    rise: 0.7833094814682817
    off_axis_deg: 16.775717171908695
    tremor: 0.008216875892009989
  label: down
  faults: []
- name: cube-down-11
  object:
    shape: cube
    mass: 0.24040861052457202
    friction: 1.4972265542867553
  sensor_noise: 0.7772691008092334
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
    magnitude: 1.9616408648922103
    onset: 0.5
    duration: 1.3226650123922468
    rise: 0.24703379505885267
    off_axis_deg: 18.30057144051236
    tremor: 0.074670120259893
  label: down
  faults: []
- name: cube-down-12
  object:
    shape: cube
    mass: 0.232172069926665
    friction: 1.0811745852701402
  sensor_noise: 1.091286535872512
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
    magnitude: 3.1854715911396787
    onset: 0.5
    duration: 1.8339273694323308
    rise: 0.6812188707900917
    off_axis_deg: 15.959158164146196
    tremor: 0.04568962067002541
  label: down
  faults: []
- name: cube-down-13
  object:
    shape: cube
    mass: 0.33648833887547974
    friction: 0.7833147243753897
  sensor_noise: 0.9948823344276321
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
    magnitude: 1.3499675187174471
    onset: 0.5
    duration: 1.9946104820899768
    rise: 0.599622275727522
    off_axis_deg: 12.282919342913171
    tremor: 0.02066063897257626
  label: down
  faults: []
- name: cube-down-14
  object:
    shape: cube
    mass: 0.4095947305997241
    friction: 0.9063276823957833
  sensor_noise: 0.8439756253111765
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
    magnitude: 4.345411810280493
    onset: 0.5
    duration: 1.5508992699298263
    rise: 0.6503591402564931
    off_axis_deg: 2.773635392670628
    tremor: 0.060672807345271876
  label: down
  faults: []
- name: cube-down-15
  object:
    shape: cube
    mass: 0.47472596743161616
    friction: 1.2882075263405284
  sensor_noise: 1.524342624826823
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
    magnitude: 1.7493243832666425
    onset: 0.5
    duration: 1.2174939729621923
    rise: 0.2852653136659013
    off_axis_deg: 16.945064370365117
    tremor: 0.07945698642738314
  label: down
  faults: []
- name: cube-down-16
  object:
    shape: cube
    mass: 0.11866664377041654
    friction: 0.9228408395963271
  sensor_noise: 1.838645062237331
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
    magnitude: 2.901302475771136
    onset: 0.5
    duration: 1.5879447993949998
    rise: 0.7796903023855513
    off_axis_deg: 13.955922585496406
    tremor: 0.06309279726609864
  label: down
  faults: []
- name: cube-down-17
  object:
    shape: cube
    mass: 0.11585800834419868
    friction: 1.2600312588776674
  sensor_noise: 0.8539437753345129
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
    magnitude: 3.8331048642479013
    onset: 0.5
    duration: 1.124641897797697
    rise: 0.236622160378336
    off_axis_deg: 10.093423312504079
    tremor: 0.06773530732445933
  label: down
  faults: []
- name: cube-down-18
  object:
    shape: cube
    mass: 0.33949943074488503
    friction: 0.7748141826365986
  sensor_noise: 1.684140873480187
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
    magnitude: 2.166711037786751
    onset: 0.5
    duration: 1.7804506018481454
    rise: 0.4196219821648679
    off_axis_deg: 5.364800274946722
    tremor: 0.02368884451381078
  label: down
  faults: []
- name: cube-down-19
  object:
    shape: cube
    mass: 0.2292112058195908
    friction: 0.5320631970951206
  sensor_noise: 1.4638577194893465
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
    magnitude: 2.3688338378402207
    onset: 0.5
    duration: 1.617099259952886
    rise: 0.2824083392580556
    off_axis_deg: 2.4664931016185387
    tremor: 0.028861862931899705
  label: down
  faults: []
- name: cube-down-20
  object:
    shape: cube
    mass: 0.42998459035172354
    friction: 1.102521821561465
  sensor_noise: 0.5900441405632844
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
    magnitude: 3.8482701553016674
    onset: 0.5
    duration: 1.674101090843085
    rise: 0.34776723347748284
    off_axis_deg: 0.2817438676611794
    tremor: 0.030589121688976633
  label: down
  faults: []
- name: cube-down-21
  object:
    shape: cube
    mass: 0.24836976746415973
    friction: 0.9813416350822725
  sensor_noise: 1.5182295439094535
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
    magnitude: 4.946547618289587
    onset: 0.5
    duration: 1.972544803355253
    rise: 0.6978911688252732
    off_axis_deg: 7.53049510431161
    tremor: 0.06665899098752681
  label: down
  faults: []
- name: cube-down-22
  object:
    shape: cube
    mass: 0.47023705516479614
    friction: 1.0185967049330031
  sensor_noise: 1.1034907991413068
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
    magnitude: 1.7333880161770931
    onset: 0.5
    duration: 1.7836308591432468
    rise: 0.5759486116653932
    off_axis_deg: 10.930067752834994
    tremor: 0.06401523206696116
  label: down
  faults: []
- name: cube-down-23
  object:
    shape: cube
    mass: 0.09456919296215271
    friction: 0.5594743134165098
  sensor_noise: 1.0966513961485198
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
    magnitude: 3.2060381941001084
    onset: 0.5
    duration: 1.8918870030753034
    rise: 0.477897771795462
    off_axis_deg: 0.1283681440468709
    tremor: 0.07530901559385529
  label: down
  faults: []
- name: cube-joint_grasp-0
  object:
    shape: cube
    mass: 0.4382602152272058
    friction: 1.4783455059158774
  sensor_noise: 0.9339701436702179
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.40313739825949346
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07731773859425489
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-1
  object:
    shape: cube
    mass: 0.3204225568859314
    friction: 0.7212949554030531
  sensor_noise: 1.3693893649211708
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.36930167295474814
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08625152180929001
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-2
  object:
    shape: cube
    mass: 0.3110079431767925
    friction: 1.0106382504730131
  sensor_noise: 1.8929756445036472
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.28493635346376756
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07456461503055654
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-3
  object:
    shape: cube
    mass: 0.3940594248489958
    friction: 1.1684621477389046
  sensor_noise: 1.320186170879858
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.21962330963570748
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03338816137133406
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-4
  object:
    shape: cube
    mass: 0.42097006015638266
    friction: 1.235299958733286
  sensor_noise: 1.463657631328764
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4705158244014279
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08279797740766687
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-5
  object:
    shape: cube
    mass: 0.4589096941281408
    friction: 1.2909307881014898
  sensor_noise: 1.1265961019567265
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.38367878764000896
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0805415909178442
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-6
  object:
    shape: cube
    mass: 0.23552647223793594
    friction: 0.783236240923322
  sensor_noise: 1.2111440326742247
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.134454357901016
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05041991318267289
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-7
  object:
    shape: cube
    mass: 0.40145581214827775
    friction: 1.1050986882624487
  sensor_noise: 1.7008890556757692
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2581091327671117
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0975147225703669
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-8
  object:
    shape: cube
    mass: 0.32964922208727965
    friction: 1.3181690152454477
  sensor_noise: 0.6518051789174883
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.21424149494264327
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.024152792559299766
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-9
  object:
    shape: cube
    mass: 0.05993825816440621
    friction: 0.7120285171913782
  sensor_noise: 1.835474617261628
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2613666946619402
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.02511251521659146
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-10
  object:
    shape: cube
    mass: 0.08372839293765655
    friction: 1.1516090615832018
  sensor_noise: 1.5009418583226048
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.24407613687101817
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09795151766679996
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-11
  object:
    shape: cube
    mass: 0.05097185133593362
    friction: 0.7082107577770225
  sensor_noise: 1.3383933861904658
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.20375845612097634
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08507083622465356
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-12
  object:
    shape: cube
    mass: 0.10502727199294884
    friction: 0.8719716312661008
  sensor_noise: 1.5129501405268657
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.14765217056978971
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03741963966098503
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-13
  object:
    shape: cube
    mass: 0.20675197696274122
    friction: 1.1245436494337389
  sensor_noise: 1.2330728885672178
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4854355817274385
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09493628814363159
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-14
  object:
    shape: cube
    mass: 0.25999904863513684
    friction: 0.7029825473824255
  sensor_noise: 0.9420984671457837
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3738089096172573
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.028699775696819065
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-15
  object:
    shape: cube
    mass: 0.07819792056959508
    friction: 0.7569295134507326
  sensor_noise: 1.3669357005743974
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.48517920039002504
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04650512566028448
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-16
  object:
    shape: cube
    mass: 0.08980040463692845
    friction: 1.2904976771473269
  sensor_noise: 1.8123120602785314
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2432757532666311
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06044475073294123
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-17
  object:
    shape: cube
    mass: 0.3584998683640064
    friction: 1.1799880465848738
  sensor_noise: 1.5913791863410458
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3638150375990151
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.021255453678087115
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-18
  object:
    shape: cube
    mass: 0.20677376269186887
    friction: 0.5751363069260288
  sensor_noise: 0.5825972127284886
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.20916698964132416
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08466809331218839
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-19
  object:
    shape: cube
    mass: 0.16073426437119337
    friction: 0.9886264405961239
  sensor_noise: 1.5343819359700075
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.28379648987031186
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0749475181065452
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-20
  object:
    shape: cube
    mass: 0.4550037996426481
    friction: 1.408516718183833
  sensor_noise: 0.9077439157574887
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2791875037626773
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04441135758725215
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-21
  object:
    shape: cube
    mass: 0.41630530699178375
    friction: 0.780008289573712
  sensor_noise: 1.0892637092016322
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.15967930024035815
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03543807788264128
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-22
  object:
    shape: cube
    mass: 0.30763436585626547
    friction: 0.5331009447632208
  sensor_noise: 1.745622914201061
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.18324498837352068
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.041721963687742974
  label: joint_grasp
  faults: []
- name: cube-joint_grasp-23
  object:
    shape: cube
    mass: 0.056658229822677195
    friction: 1.485405695332716
  sensor_noise: 1.9585779977236168
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.39449646568473307
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07732771299011089
  label: joint_grasp
  faults: []
- name: cube-twist-0
  object:
    shape: cube
    mass: 0.051873959062646934
    friction: 0.9401837234411131
  sensor_noise: 0.8125454138424166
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
    magnitude: 0.02356975678496555
    onset: 0.5
    duration: 1.3547677621219352
    rise: 0.511484222744311
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-1
  object:
    shape: cube
    mass: 0.2989761218029795
    friction: 0.6406390159328633
  sensor_noise: 0.5661965797045243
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
    magnitude: 0.032221162131365826
    onset: 0.5
    duration: 1.3636337001399514
    rise: 0.43763168095813854
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-2
  object:
    shape: cube
    mass: 0.32905361233484565
    friction: 0.7401740590306578
  sensor_noise: 1.455533859770418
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
    magnitude: 0.018335213339268637
    onset: 0.5
    duration: 0.8904729950966971
    rise: 0.21269424949807292
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-3
  object:
    shape: cube
    mass: 0.30506820597890993
    friction: 1.3804563290620093
  sensor_noise: 0.8408165413747177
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
    magnitude: 0.025715488378131916
    onset: 0.5
    duration: 1.364381890421328
    rise: 0.491211370403051
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-4
  object:
    shape: cube
    mass: 0.31654549660160575
    friction: 0.9459366969562182
  sensor_noise: 1.2965715658898105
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
    magnitude: 0.02531950009135843
    onset: 0.5
    duration: 1.545340551787657
    rise: 0.5427342445202259
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-5
  object:
    shape: cube
    mass: 0.13721957031913423
    friction: 0.9596701506283233
  sensor_noise: 0.5947188030762466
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
    magnitude: 0.023981000507538715
    onset: 0.5
    duration: 1.342335912835317
    rise: 0.21409031878520668
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-6
  object:
    shape: cube
    mass: 0.30408590796824236
    friction: 0.5136688374219702
  sensor_noise: 1.0470662313265153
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
    magnitude: 0.018235181800351056
    onset: 0.5
    duration: 1.4493146540855797
    rise: 0.4587628505808039
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-7
  object:
    shape: cube
    mass: 0.37796282671173265
    friction: 0.8853923773680734
  sensor_noise: 1.1030290715910862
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
    magnitude: 0.01697817301312082
    onset: 0.5
    duration: 1.6822718715861478
    rise: 0.541976716120812
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-8
  object:
    shape: cube
    mass: 0.1810802789868507
    friction: 1.1763774728355925
  sensor_noise: 1.007525046253215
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
    magnitude: 0.029466531409552514
    onset: 0.5
    duration: 1.1142923190721272
    rise: 0.26669438437697923
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-9
  object:
    shape: cube
    mass: 0.13142246783701497
    friction: 1.084347576154118
  sensor_noise: 1.8486045298198408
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
    magnitude: 0.011136407269108556
    onset: 0.5
    duration: 1.3637235042103342
    rise: 0.28146905210357087
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-10
  object:
    shape: cube
    mass: 0.24162748041584003
    friction: 1.3048653714899632
  sensor_noise: 1.1419077480694995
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
    magnitude: 0.03724557561042152
    onset: 0.5
    duration: 1.5377437425968712
    rise: 0.4917870045260602
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-11
  object:
    shape: cube
    mass: 0.4035997693148326
    friction: 1.3580463176015307
  sensor_noise: 1.8132158951776147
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
    magnitude: 0.01837747181870649
    onset: 0.5
    duration: 1.4915516597979925
    rise: 0.438636219778743
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-12
  object:
    shape: cube
    mass: 0.46654649428062694
    friction: 0.8981921280542183
  sensor_noise: 1.9463137483082502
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
    magnitude: 0.02941033727563179
    onset: 0.5
    duration: 1.1900081137451468
    rise: 0.254399705413434
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-13
  object:
    shape: cube
    mass: 0.3511927793520725
    friction: 1.2559915192152624
  sensor_noise: 1.8431065978486585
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
    magnitude: 0.010598006702574197
    onset: 0.5
    duration: 0.963761173274641
    rise: 0.31021530148842485
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-14
  object:
    shape: cube
    mass: 0.08561966843946855
    friction: 1.0948676332721174
  sensor_noise: 1.0552620935824155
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
    magnitude: 0.023483452600208253
    onset: 0.5
    duration: 1.1632961407460947
    rise: 0.3979286242583189
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-15
  object:
    shape: cube
    mass: 0.05578402636295914
    friction: 0.891962726959734
  sensor_noise: 1.9822422404707185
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
    magnitude: 0.03233243859631344
    onset: 0.5
    duration: 1.0847622520778182
    rise: 0.21176277481871741
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-16
  object:
    shape: cube
    mass: 0.19823875603060348
    friction: 1.4640258769876557
  sensor_noise: 1.8310512153419276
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
    magnitude: 0.023025315969407115
    onset: 0.5
    duration: 1.631990378762225
    rise: 0.4931067821691088
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-17
  object:
    shape: cube
    mass: 0.190141566613711
    friction: 1.4544346336779814
  sensor_noise: 0.8611485712947807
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
    magnitude: 0.0393763643870902
    onset: 0.5
    duration: 1.7023364555769902
    rise: 0.5950009026194507
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-18
  object:
    shape: cube
    mass: 0.14850957387341832
    friction: 0.589537917393476
  sensor_noise: 1.7446170553334892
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
    magnitude: 0.028141722047902246
    onset: 0.5
    duration: 1.3799816054469414
    rise: 0.37081503787151393
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-19
  object:
    shape: cube
    mass: 0.4138118668393699
    friction: 1.0585080066901007
  sensor_noise: 1.3895971377006622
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
    magnitude: 0.022093261789335114
    onset: 0.5
    duration: 1.4209888364269525
    rise: 0.4213430273434061
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-20
  object:
    shape: cube
    mass: 0.4840998298572034
    friction: 1.2148885909904172
  sensor_noise: 0.7527961223719718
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
    magnitude: 0.03874207409466738
    onset: 0.5
    duration: 1.4150006534156838
    rise: 0.2538052494528586
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-21
  object:
    shape: cube
    mass: 0.39222918792400285
    friction: 1.3837504459941719
  sensor_noise: 0.9166147391158992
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
    magnitude: 0.019889386922674925
    onset: 0.5
    duration: 1.0103913446174166
    rise: 0.2209848667682145
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-22
  object:
    shape: cube
    mass: 0.1811008183248805
    friction: 1.1288941821528446
  sensor_noise: 0.8540490794725034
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
    magnitude: 0.028186379188667288
    onset: 0.5
    duration: 1.4607018361694037
    rise: 0.5639232906056231
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-twist-23
  object:
    shape: cube
    mass: 0.19983213477598927
    friction: 1.059277733607758
  sensor_noise: 1.0191830522427323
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
    magnitude: 0.030748964591177874
    onset: 0.5
    duration: 1.1675661458250082
    rise: 0.4922342338686155
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cube-bump-0
  object:
    shape: cube
    mass: 0.24606673383749966
    friction: 0.5901059473097922
  sensor_noise: 0.8193748302242099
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
    magnitude: 6.5607088483201625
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
    mass: 0.3235362486623495
    friction: 1.3656399954131575
  sensor_noise: 1.598708004067268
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
    magnitude: 4.991107719424593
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
    mass: 0.13654331141517873
    friction: 1.160979577225991
  sensor_noise: 1.0135085974430584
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
    magnitude: 8.595344031814854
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
    mass: 0.49443244882249693
    friction: 1.3505194549455724
  sensor_noise: 0.930092779931749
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
    magnitude: 6.411036795500936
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
    mass: 0.23916899311719025
    friction: 1.4629192110942992
  sensor_noise: 1.4795706888077318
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
    magnitude: 8.717196185262956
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
    mass: 0.36994472310643245
    friction: 1.2727381978327055
  sensor_noise: 1.9989227447801445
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
    magnitude: 3.2808156045759587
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
    mass: 0.18036253781792683
    friction: 1.2993227803086163
  sensor_noise: 0.6406693613560508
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
    magnitude: 4.282765767755677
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
    mass: 0.3663833585337919
    friction: 1.4309426446100275
  sensor_noise: 1.6027185590492683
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
    magnitude: 4.303446235872414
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
    mass: 0.4344601737676116
    friction: 1.0836870032876873
  sensor_noise: 1.4287148235670228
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
    magnitude: 6.071794193428676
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
    mass: 0.49270779718645835
    friction: 0.7208495376863935
  sensor_noise: 1.5644545551893625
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
    magnitude: 4.903908152823655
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
    mass: 0.1836079594203735
    friction: 1.4157842493959873
  sensor_noise: 1.1066954254651953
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
    magnitude: 8.730117687712982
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
    mass: 0.21241473004758749
    friction: 1.2147030687093079
  sensor_noise: 1.0572976686476316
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
    magnitude: 7.226558547298199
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
    mass: 0.24963177055873897
    friction: 1.052666516096422
  sensor_noise: 1.351205474173633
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
    magnitude: 4.780514839250493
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
    mass: 0.4942229946245843
    friction: 1.006936325389508
  sensor_noise: 1.6740530643010103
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
    magnitude: 4.67336359435384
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
    mass: 0.20199034611756655
    friction: 1.0274130475346315
  sensor_noise: 1.1370246829301154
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
    magnitude: 3.4402693718252046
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
    mass: 0.1968676154620333
    friction: 1.2660364355040339
  sensor_noise: 1.3884724462181643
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
    magnitude: 7.556981439136796
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-16
  object:
    shape: cube
    mass: 0.24220738360952193
    friction: 1.4023159066720838
  sensor_noise: 1.3008696772335893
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
    magnitude: 9.966285085246964
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-17
  object:
    shape: cube
    mass: 0.08685674309459071
    friction: 1.309268242318378
  sensor_noise: 1.150645364519467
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
    magnitude: 5.788776444407048
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-18
  object:
    shape: cube
    mass: 0.16405833952543247
    friction: 1.2743484566218497
  sensor_noise: 1.546566446332277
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
    magnitude: 3.9848588615481155
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-19
  object:
    shape: cube
    mass: 0.431702279157091
    friction: 1.4264718951213289
  sensor_noise: 0.5039510892981149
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
    magnitude: 9.463914159178975
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-20
  object:
    shape: cube
    mass: 0.09581908285138037
    friction: 0.9271916518906659
  sensor_noise: 1.367008018579196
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
    magnitude: 9.061619150698927
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-21
  object:
    shape: cube
    mass: 0.13582804346063612
    friction: 0.5059379436356926
  sensor_noise: 0.7078902841386872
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
    magnitude: 3.316590835689251
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-22
  object:
    shape: cube
    mass: 0.13352487681645692
    friction: 0.9547551995399236
  sensor_noise: 0.7217659034029666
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
    magnitude: 7.731655633050434
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cube-bump-23
  object:
    shape: cube
    mass: 0.3062520355987232
    friction: 0.953488100190134
  sensor_noise: 1.3666353568657348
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
    magnitude: 8.378829943497433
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
    mass: 0.12493681418509121
    friction: 0.5546285584196727
  sensor_noise: 0.6271593697275878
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
    magnitude: 6.64865348769474
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 4.639095639052924
    tremor: 0.05981544867361108
    rate: 6.622112768798061
  label: back
  faults: []
- name: cube-insist-1
  object:
    shape: cube
    mass: 0.47695041640329233
    friction: 0.884248332992841
  sensor_noise: 1.560104612902622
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
    magnitude: 6.251598917768129
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 9.932528946907425
    tremor: 0.013251649157509862
    rate: 5.347875780540938
  label: back
  faults: []
- name: cube-insist-2
  object:
    shape: cube
    mass: 0.4353130252365452
    friction: 0.6405430359753602
  sensor_noise: 0.5033841026111081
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
    magnitude: 7.50232011945538
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 12.10468863032834
    tremor: 0.030153312473827996
    rate: 2.0566244995159293
  label: back
  faults: []
- name: cube-insist-3
  object:
    shape: cube
    mass: 0.22472945698309138
    friction: 0.9291795155857995
  sensor_noise: 1.188367486263138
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
    magnitude: 5.863366074087893
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 8.702783460643175
    tremor: 0.05918365001547235
    rate: 3.6238868021745514
  label: back
  faults: []
- name: cube-insist-4
  object:
    shape: cube
    mass: 0.35984748902060193
    friction: 0.64565018722408
  sensor_noise: 1.5044006974614852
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
    magnitude: 6.548927634894697
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 15.004047001302336
    tremor: 0.018092175815386097
    rate: 2.884256817061609
  label: back
  faults: []
- name: cube-insist-5
  object:
    shape: cube
    mass: 0.23529515385362015
    friction: 0.622537446651895
  sensor_noise: 1.470496940273879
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
    magnitude: 7.493914278871571
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 14.30347603979847
    tremor: 0.07441288472253997
    rate: 8.628103181087528
  label: back
  faults: []
- name: cube-insist-6
  object:
    shape: cube
    mass: 0.3646244307594972
    friction: 1.0561617838233892
  sensor_noise: 0.8431005675230357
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
    magnitude: 5.51311149817105
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 16.526489985007203
    tremor: 0.014351970190437697
    rate: 6.253909406020849
  label: back
  faults: []
- name: cube-insist-7
  object:
    shape: cube
    mass: 0.35771299247959326
    friction: 0.7501604033963672
  sensor_noise: 1.677873624828558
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
    magnitude: 5.017605564039154
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 5.911115686788597
    tremor: 0.06259516493216787
    rate: 4.73599659012875
  label: back
  faults: []
- name: cube-insist-8
  object:
    shape: cube
    mass: 0.23068958311985321
    friction: 1.2193132110438945
  sensor_noise: 1.2013964685117204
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
    magnitude: 7.934878238844632
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 16.956222030564
    tremor: 0.006128520377720798
    rate: 4.933978557312754
  label: back
  faults: []
- name: cube-insist-9
  object:
    shape: cube
    mass: 0.18920345218107398
    friction: 0.7136284488435701
  sensor_noise: 0.811653398066041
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
    magnitude: 5.948796772775644
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 9.754371617354472
    tremor: 0.03871401163931853
    rate: 5.468940731832029
  label: back
  faults: []
- name: cube-insist-10
  object:
    shape: cube
    mass: 0.3102457345584262
    friction: 1.031226299714279
  sensor_noise: 1.54667353652967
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
    magnitude: 5.386660328851152
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 4.270504505679098
    tremor: 0.01745174246313698
    rate: 2.6199245839060765
  label: back
  faults: []
- name: cube-insist-11
  object:
    shape: cube
    mass: 0.29837483091350886
    friction: 1.144489787625956
  sensor_noise: 1.4121109753750731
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
    magnitude: 7.662573345917904
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.6574810507250883
    tremor: 0.07684516942169117
    rate: 3.718883243226605
  label: back
  faults: []
- name: cube-insist-12
  object:
    shape: cube
    mass: 0.46774944038761584
    friction: 0.9181894103138699
  sensor_noise: 0.8626839501090547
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
    magnitude: 4.096592294637476
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.7306439380861551
    tremor: 0.015124423087313712
    rate: 2.0401922219530197
  label: back
  faults: []
- name: cube-insist-13
  object:
    shape: cube
    mass: 0.08631815158149228
    friction: 0.5362005234742646
  sensor_noise: 0.9078445624684612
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
    magnitude: 7.25255321448369
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.145139890394548
    tremor: 0.038784779914151926
    rate: 5.947522715355004
  label: back
  faults: []
- name: cube-insist-14
  object:
    shape: cube
    mass: 0.2817062502930223
    friction: 0.7156200674421234
  sensor_noise: 0.6206581860851335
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
    magnitude: 7.740673036151258
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 3.8706433771125393
    tremor: 0.05010743318619549
    rate: 7.226120018150114
  label: back
  faults: []
- name: cube-insist-15
  object:
    shape: cube
    mass: 0.15867729815694953
    friction: 0.9267392845251676
  sensor_noise: 0.5531988658892315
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
    magnitude: 4.296308176278356
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 9.611128856889088
    tremor: 0.06851880788720656
    rate: 8.967520578683866
  label: back
  faults: []
- name: cube-insist-16
  object:
    shape: cube
    mass: 0.23094610023379292
    friction: 1.2786809496179223
  sensor_noise: 1.6166460888122756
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
    magnitude: 6.815452033940568
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 12.892054353733297
    tremor: 0.07351298793925716
    rate: 5.735071982839361
  label: back
  faults: []
- name: cube-insist-17
  object:
    shape: cube
    mass: 0.1051999097073579
    friction: 0.7326136367662028
  sensor_noise: 0.7018997435700302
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
    magnitude: 4.226251155044915
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 17.98739467702387
    tremor: 0.010005356509605452
    rate: 7.6692597863075855
  label: back
  faults: []
- name: cube-insist-18
  object:
    shape: cube
    mass: 0.38424213424162157
    friction: 0.8575834070307667
  sensor_noise: 1.37802921144789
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
    magnitude: 5.43476328917995
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 10.637522277418409
    tremor: 0.01216313169344076
    rate: 9.841300443014621
  label: back
  faults: []
- name: cube-insist-19
  object:
    shape: cube
    mass: 0.3929459645686705
    friction: 1.2137665388716048
  sensor_noise: 1.0439630119262722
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
    magnitude: 6.234132092985392
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 1.6853259321108927
    tremor: 0.07580719804058783
    rate: 7.390313841724877
  label: back
  faults: []
- name: cube-insist-20
  object:
    shape: cube
    mass: 0.13280331297256037
    friction: 1.326472246303724
  sensor_noise: 1.8802147372179918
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
    magnitude: 5.623078635110278
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 5.236827070371364
    tremor: 0.016887703859621447
    rate: 9.44594357189261
  label: back
  faults: []
- name: cube-insist-21
  object:
    shape: cube
    mass: 0.2844170456231213
    friction: 1.048719032635982
  sensor_noise: 1.56044003278079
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
    magnitude: 4.2152454925217775
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 19.604918851644968
    tremor: 0.023467430095730855
    rate: 5.4819794640417
  label: back
  faults: []
- name: cube-insist-22
  object:
    shape: cube
    mass: 0.4090933137998709
    friction: 1.4195202377036198
  sensor_noise: 1.6273881792030807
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
    magnitude: 4.743676820028423
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 11.604695529912322
    tremor: 0.005440490127686824
    rate: 5.509963862308936
  label: back
  faults: []
- name: cube-insist-23
  object:
    shape: cube
    mass: 0.40733014942508694
    friction: 1.1889100750798
  sensor_noise: 1.624462797433433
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
    magnitude: 5.652956523697059
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 4.91804577685633
    tremor: 0.009487663276513816
    rate: 4.418748309562866
  label: back
  faults: []
- name: cube-approach-0
  object:
    shape: cube
    mass: 0.44492594895158993
    friction: 1.4301035273470841
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7877490982427191
    displacement:
    - 0.09722584597740778
    - 0.15449894630887678
    - -0.08299032512987774
    turn_deg:
    - -11.055028137867176
    - -4.887255785793762
    - 50.65491237228778
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.8795405600756743
    onset: 1.7013312354202625
    duration: 2.258548884088922
    rise: 0.7836430107127563
    off_axis_deg: 3.3493268060290338
    tremor: 0.016051954296570373
  label: approach
  faults: []
- name: cube-approach-1
  object:
    shape: cube
    mass: 0.4110201910734785
    friction: 1.4297381622234604
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2097325662569407
    displacement:
    - -0.28076302348387083
    - 0.3756692713939064
    - 0.04331546904464001
    turn_deg:
    - -16.1768181229282
    - -13.526891062565822
    - -79.35522981001667
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.2985473876915195
    onset: 2.709130453148625
    duration: 1.534372953617932
    rise: 0.5671334340674796
    off_axis_deg: 10.673262444029776
    tremor: 0.06180448525997067
  label: approach
  faults: []
- name: cube-approach-2
  object:
    shape: cube
    mass: 0.38580408759191054
    friction: 0.5050015891819952
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.6770721824769738
    displacement:
    - 0.03991102990257167
    - 0.28267572899714055
    - -0.017016569507550948
    turn_deg:
    - -8.457062970543701
    - 6.162232864593691
    - -81.64745228645012
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.336182128455162
    onset: 1.8243049405101806
    duration: 1.579249032495835
    rise: 0.5591720960778757
    off_axis_deg: 9.614578006535147
    tremor: 0.028398723523029724
  label: approach
  faults: []
- name: cube-approach-3
  object:
    shape: cube
    mass: 0.4157947266580584
    friction: 1.4602574494420417
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0191109423020068
    displacement:
    - 0.2937733548589711
    - 0.4333038898577777
    - -0.14323258960850263
    turn_deg:
    - 6.999089530638121
    - -1.0820447000832187
    - 8.264842192773557
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.8910324460894463
    onset: 1.6342908261439764
    duration: 1.9560836486271551
    rise: 0.7470534808100584
    off_axis_deg: 14.056451671679662
    tremor: 0.0008757802797864223
  label: approach
  faults: []
- name: cube-approach-4
  object:
    shape: cube
    mass: 0.0941368507364041
    friction: 0.8892025690026386
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8895492062855621
    displacement:
    - -0.030544789569566633
    - 0.06780498804171023
    - -0.30561697658940146
    turn_deg:
    - -0.629074167863896
    - 0.23892572089144767
    - -84.26478082650505
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.3179830743138794
    onset: 1.5824085669078087
    duration: 1.9168647901082716
    rise: 0.6288005283208375
    off_axis_deg: 1.7951175728395907
    tremor: 0.020993482371627
  label: approach
  faults: []
- name: cube-approach-5
  object:
    shape: cube
    mass: 0.4597480479606997
    friction: 0.5123111893156688
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9836368899362068
    displacement:
    - 0.013528603587948574
    - -0.2968052042944678
    - -0.5180447729120535
    turn_deg:
    - 1.8070650215173705
    - -11.643767855796536
    - -86.50102963882192
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.5762362716825304
    onset: 2.3321556441379814
    duration: 1.3755784427341164
    rise: 0.4252058650933507
    off_axis_deg: 13.65741702474675
    tremor: 0.06591360919421056
  label: approach
  faults: []
- name: cube-approach-6
  object:
    shape: cube
    mass: 0.05378450040518895
    friction: 0.5101195333090015
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7549193476473808
    displacement:
    - 0.059813480599922135
    - -0.14361627145900194
    - 0.14108784651877315
    turn_deg:
    - -7.864077341474001
    - -20.203110113669275
    - -76.8632748785102
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.844522117682456
    onset: 1.556525866291904
    duration: 1.98255460676119
    rise: 0.48962254754244355
    off_axis_deg: 4.9343513772049015
    tremor: 0.033129107873164226
  label: approach
  faults: []
- name: cube-approach-7
  object:
    shape: cube
    mass: 0.45137058121247664
    friction: 0.9409875590065143
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9688572684064755
    displacement:
    - 0.21121495808546897
    - -0.2566823952674189
    - 0.13812625015846616
    turn_deg:
    - 15.250055191806931
    - 0.15771293853822327
    - -61.30939733482455
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.6767395326245191
    duration: 1.4175562426921777
    rise: 0.3570580922671216
    off_axis_deg: 14.628008928889786
    tremor: 0.02539777334259723
  label: approach
  faults: []
- name: cube-approach-8
  object:
    shape: cube
    mass: 0.320850669359446
    friction: 0.7678973951225128
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9105848193342452
    displacement:
    - -0.31785775415364104
    - -0.14132456655840198
    - 0.2058545991986483
    turn_deg:
    - -7.613175777848806
    - 21.443720810530895
    - 23.53305394229976
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.0555003307476456
    duration: 1.55968183991178
    rise: 0.2526360806887641
    off_axis_deg: 6.1571872445501725
    tremor: 0.07123525694197452
  label: approach
  faults: []
- name: cube-approach-9
  object:
    shape: cube
    mass: 0.12482866885465722
    friction: 1.257290707865513
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.09673096128508
    displacement:
    - -0.12337854769642459
    - -0.2867762709668864
    - 0.20905009416694673
    turn_deg:
    - 13.530970051890073
    - -3.1784584013697765
    - 30.34978632480093
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.5110856131129524
    onset: 1.8936672756153556
    duration: 1.8266643034571408
    rise: 0.4580997668911643
    off_axis_deg: 18.431175634773915
    tremor: 0.04839008953863554
  label: approach
  faults: []
- name: cube-approach-10
  object:
    shape: cube
    mass: 0.1757622464068916
    friction: 1.2746267707444359
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9142549381893369
    displacement:
    - -0.2565146352709588
    - 0.0051254253012830075
    - -0.22600736988390532
    turn_deg:
    - 18.921793005241177
    - -3.561536867164936
    - -65.13356500491928
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.229980567428083
    duration: 1.7580469804515648
    rise: 0.6285418113858041
    off_axis_deg: 0.9826962890709656
    tremor: 0.020593810995669103
  label: approach
  faults: []
- name: cube-approach-11
  object:
    shape: cube
    mass: 0.2718841912879744
    friction: 0.9037357969894164
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8978702366654436
    displacement:
    - -0.4245078274655939
    - -0.050152317091734525
    - 0.2901180360948083
    turn_deg:
    - -17.662365146805964
    - -13.267531728924663
    - 45.45041204038719
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.8473377642611748
    duration: 2.244576449576479
    rise: 0.7958597680404607
    off_axis_deg: 19.396000712129503
    tremor: 0.048200941562880684
  label: approach
  faults: []
- name: cube-approach-12
  object:
    shape: cube
    mass: 0.09459617251838356
    friction: 1.4731836527139726
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1151312137152682
    displacement:
    - 0.4629467404769441
    - 0.35279133258651496
    - 0.11824548338550774
    turn_deg:
    - 15.57384572327061
    - 0.01485899550512557
    - -34.43309963796927
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.8838479042269896
    onset: 2.451958052433447
    duration: 2.1611304642028344
    rise: 0.7194063933868722
    off_axis_deg: 0.3513184866679486
    tremor: 0.026987838715725562
  label: approach
  faults: []
- name: cube-approach-13
  object:
    shape: cube
    mass: 0.18061106846452807
    friction: 1.0019153172317168
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8046715303848921
    displacement:
    - -0.01558777952027977
    - 0.04098590610803482
    - -0.24583125044821738
    turn_deg:
    - 4.147750825695179
    - -7.618388047553641
    - -85.9099343643324
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.962456637986126
    onset: 1.7917042658137092
    duration: 1.2442788624708396
    rise: 0.20816607293566866
    off_axis_deg: 0.1393664230115066
    tremor: 0.07765496886883132
  label: approach
  faults: []
- name: cube-approach-14
  object:
    shape: cube
    mass: 0.16896547515323815
    friction: 0.8435826680199442
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9394242677199833
    displacement:
    - -0.15450193176034624
    - -0.4240671111486035
    - -0.34185762618162263
    turn_deg:
    - -5.278921054298524
    - 8.21606082220443
    - 39.33888678856991
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.5018754229384041
    duration: 1.725331661532079
    rise: 0.7276631278510044
    off_axis_deg: 0.9265714628411881
    tremor: 0.021461014830983373
  label: approach
  faults: []
- name: cube-approach-15
  object:
    shape: cube
    mass: 0.15573825420945447
    friction: 1.2552999947994803
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.11933061172541
    displacement:
    - 0.10461969288905049
    - -0.21881674970145407
    - 0.38792663084970336
    turn_deg:
    - 16.470066325534177
    - 23.159081105652536
    - 0.9113826442517592
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.3734100367397417
    onset: 2.4214911443308162
    duration: 1.7590728102034774
    rise: 0.5788210057561998
    off_axis_deg: 2.122506483956783
    tremor: 0.05785725806052531
  label: approach
  faults: []
- name: cube-approach-16
  object:
    shape: cube
    mass: 0.2632215729055837
    friction: 0.9979208769664868
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7790583420329524
    displacement:
    - 0.3742311280553777
    - -0.15983665538761782
    - -0.07035098425256733
    turn_deg:
    - 28.496566605989305
    - -8.0751661992953
    - 71.35048793659769
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.0987870373285
    duration: 1.4643339618909477
    rise: 0.42800455732898046
    off_axis_deg: 7.4922985849242725
    tremor: 0.03279727573745864
  label: approach
  faults: []
- name: cube-approach-17
  object:
    shape: cube
    mass: 0.11450649626580443
    friction: 1.2695110503932798
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7305955676374012
    displacement:
    - -0.12758644841654304
    - -0.02899248067097953
    - -0.18790623418262983
    turn_deg:
    - 0.34540290345364394
    - 0.0015931744882613612
    - 65.3684678421134
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.6932273102010207
    onset: 1.7796059718973058
    duration: 1.6440780437568843
    rise: 0.37903858298325555
    off_axis_deg: 17.661133202554375
    tremor: 0.031669749998095215
  label: approach
  faults: []
- name: cube-approach-18
  object:
    shape: cube
    mass: 0.42081545584614855
    friction: 0.9073428802789381
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.867113671760185
    displacement:
    - 0.13803558255766615
    - -0.13354468152372792
    - -0.23209766597104556
    turn_deg:
    - -24.997634893813213
    - 11.170170657555198
    - 24.532593128798936
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.6085183753476118
    onset: 2.2420406155159043
    duration: 1.5764278696216307
    rise: 0.28972886617775123
    off_axis_deg: 8.385394299007112
    tremor: 0.07177049632065323
  label: approach
  faults: []
- name: cube-approach-19
  object:
    shape: cube
    mass: 0.36565580854175184
    friction: 0.9117693276519139
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7715915138460652
    displacement:
    - 0.10601120689279948
    - 0.22162020458295295
    - 0.043927241775225154
    turn_deg:
    - 13.534155738380424
    - -5.331114525416746
    - 68.57499818554544
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.8783165673146431
    duration: 2.034280013114575
    rise: 0.7289136031712209
    off_axis_deg: 15.1889767939088
    tremor: 0.036699870230874926
  label: approach
  faults: []
- name: cube-approach-20
  object:
    shape: cube
    mass: 0.45186428545423435
    friction: 1.490105529747268
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2322039554014281
    displacement:
    - 0.5731712136804183
    - 0.07110617066856935
    - 0.1578442703145473
    turn_deg:
    - 13.170930424621362
    - -18.663117535612386
    - -15.114175176550617
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.3104112382925086
    onset: 2.708761131191941
    duration: 1.7643202724180713
    rise: 0.6143849626763853
    off_axis_deg: 8.7372347133367
    tremor: 0.016234143374564507
  label: approach
  faults: []
- name: cube-approach-21
  object:
    shape: cube
    mass: 0.27842981837125463
    friction: 0.7842545604138592
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8065709765481428
    displacement:
    - 0.2217260834577374
    - 0.25148297319335416
    - 0.23739872902533263
    turn_deg:
    - -14.36822954224275
    - 25.495961651345162
    - -77.58247887970253
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.7239581501313315
    onset: 1.534697677127352
    duration: 1.7366084920591198
    rise: 0.7042905081034287
    off_axis_deg: 4.552069088328306
    tremor: 0.05731079954725993
  label: approach
  faults: []
- name: cube-approach-22
  object:
    shape: cube
    mass: 0.3310475135935174
    friction: 1.2477638765850936
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.113432031053915
    displacement:
    - -0.2072157282859597
    - 0.10535872408729115
    - -0.31717916932710016
    turn_deg:
    - 0.026627978373204332
    - 0.06497360534670275
    - -7.190647035691086
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.028362284426915
    onset: 1.8988893793302275
    duration: 1.4958122153148081
    rise: 0.6857571629096046
    off_axis_deg: 17.292644985981195
    tremor: 0.052555459124369194
  label: approach
  faults: []
- name: cube-approach-23
  object:
    shape: cube
    mass: 0.36154031709187434
    friction: 1.272383440082396
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0126481735205588
    displacement:
    - -0.2328388885924825
    - -0.4113236346696612
    - -0.310081880583928
    turn_deg:
    - -22.23871583980628
    - 1.1228990795274159
    - 83.13937998364861
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.398694344526426
    duration: 1.6109221485871035
    rise: 0.690115930772713
    off_axis_deg: 18.97613521063522
    tremor: 0.04889904202281284
  label: approach
  faults: []
- name: cube-sequence-front-up
  object:
    shape: cube
    mass: 0.10772063980845506
    friction: 1.2885970270099625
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
    magnitude: 4.7194945615314055
    onset: 0.5
    duration: 1.4356710854785901
    rise: 0.3729084127328728
    off_axis_deg: 18.44303251746088
    tremor: 0.06497548163651941
  - kind: pull
    direction: up
    magnitude: 3.580417253251536
    onset: 2.7356710854785904
    duration: 1.9274557102209502
    rise: 0.4545211539376181
    off_axis_deg: 7.84475118267089
    tremor: 0.07614046538862684
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.46312679569954
    duration: 1.2594590300008068
    rise: 0.3870306765976619
    off_axis_deg: 18.37223907896675
    tremor: 0.07792490310100933
  label: sequence
  faults: []
- name: cube-sequence-front-down
  object:
    shape: cube
    mass: 0.3711790700855345
    friction: 1.2380986788645543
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
    magnitude: 1.133936036801229
    onset: 0.5
    duration: 1.1223631031747776
    rise: 0.24459676762149052
    off_axis_deg: 19.402182920405465
    tremor: 8.337986384716168e-05
  - kind: pull
    direction: down
    magnitude: 3.790541362193937
    onset: 2.422363103174778
    duration: 2.0180452101442494
    rise: 0.7049083847985413
    off_axis_deg: 0.5608049106171298
    tremor: 0.0672455042933262
  - kind: pull
    direction: back
    magnitude: 2.442542728281729
    onset: 5.240408313319027
    duration: 2.035389298728974
    rise: 0.6664521499851861
    off_axis_deg: 10.77666768080537
    tremor: 0.019123658453268914
  label: sequence
  faults: []
- name: cube-sequence-front-twist
  object:
    shape: cube
    mass: 0.10283299052541628
    friction: 1.1167400787155537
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
    magnitude: 2.0891175818540444
    onset: 0.5
    duration: 1.9501355102949385
    rise: 0.6864183031884596
    off_axis_deg: 2.540748898679477
    tremor: 0.06439163573953761
  - kind: torque
    axis: -pitch
    magnitude: 0.03599549795719873
    onset: 3.250135510294938
    duration: 1.3881739766008898
    rise: 0.41364081287393256
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.8557005821118704
    onset: 5.438309486895828
    duration: 1.628588925727302
    rise: 0.5331902977848069
    off_axis_deg: 3.8459783943029358
    tremor: 0.07561307514120573
  label: sequence
  faults: []
- name: cube-sequence-front-bump
  object:
    shape: cube
    mass: 0.3486546720419943
    friction: 0.7511843488782199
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
    magnitude: 4.9299565211986565
    onset: 0.5
    duration: 1.6949945367609032
    rise: 0.44371402827851625
    off_axis_deg: 5.525005532321052
    tremor: 0.05827538240819977
  - kind: impulse
    direction: back
    magnitude: 8.068442638871096
    onset: 2.9949945367609034
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.3874556580636637
    onset: 3.8149945367609037
    duration: 1.693033802622598
    rise: 0.7688405817546036
    off_axis_deg: 0.9457117531872594
    tremor: 0.0591245623967846
  label: sequence
  faults: []
- name: cube-sequence-up-front
  object:
    shape: cube
    mass: 0.26962344195780424
    friction: 1.2548055622687082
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
    magnitude: 2.342597517685205
    onset: 0.5
    duration: 1.6519979402862233
    rise: 0.2629637048347488
    off_axis_deg: 12.535050161160388
    tremor: 0.005068469363554762
  - kind: pull
    direction: front
    magnitude: 3.415939902220978
    onset: 2.9519979402862235
    duration: 1.9086553712184804
    rise: 0.5592049117870734
    off_axis_deg: 13.238971424037075
    tremor: 0.0055293167248229745
  - kind: pull
    direction: back
    magnitude: 2.973683274572931
    onset: 5.660653311504704
    duration: 1.2244701729539478
    rise: 0.3366018139749707
    off_axis_deg: 19.69091144842828
    tremor: 0.0469750795154867
  label: sequence
  faults: []
- name: cube-sequence-up-down
  object:
    shape: cube
    mass: 0.18708389153869193
    friction: 1.4150408896847462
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
    magnitude: 4.70264238643374
    onset: 0.5
    duration: 1.4731399433341466
    rise: 0.5838127343054051
    off_axis_deg: 12.650833580064756
    tremor: 0.05118445982862688
  - kind: pull
    direction: down
    magnitude: 1.1666802430578382
    onset: 2.7731399433341464
    duration: 1.3970506130825342
    rise: 0.4139731530142195
    off_axis_deg: 2.1524020436607305
    tremor: 0.04579141569301179
  - kind: pull
    direction: back
    magnitude: 4.707218538560918
    onset: 4.97019055641668
    duration: 1.5464738065384205
    rise: 0.7296765546680573
    off_axis_deg: 17.52648816005774
    tremor: 0.04747443330614281
  label: sequence
  faults: []
- name: cube-sequence-up-twist
  object:
    shape: cube
    mass: 0.06485681142363998
    friction: 1.182018194173821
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
    magnitude: 1.3214053337622391
    onset: 0.5
    duration: 1.4718413435769435
    rise: 0.644205253759426
    off_axis_deg: 18.768970796488503
    tremor: 0.059922560901686434
  - kind: torque
    axis: -pitch
    magnitude: 0.03873762807428675
    onset: 2.7718413435769436
    duration: 0.8763190490336061
    rise: 0.23773873743710291
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.3732430231513133
    onset: 4.44816039261055
    duration: 1.2901286624908805
    rise: 0.28816522636532393
    off_axis_deg: 10.760515370224905
    tremor: 0.0017885339142224145
  label: sequence
  faults: []
- name: cube-sequence-up-bump
  object:
    shape: cube
    mass: 0.1078498512190261
    friction: 1.2480648876145852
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
    magnitude: 1.8402474261216648
    onset: 0.5
    duration: 1.81730227500657
    rise: 0.6298226745793611
    off_axis_deg: 19.496159316403524
    tremor: 0.017234141556652736
  - kind: impulse
    direction: back
    magnitude: 9.254005048009653
    onset: 3.11730227500657
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.464728103315742
    onset: 3.9373022750065703
    duration: 2.030796002489709
    rise: 0.6740153529527795
    off_axis_deg: 14.342962442317456
    tremor: 0.05490084459481433
  label: sequence
  faults: []
- name: cube-sequence-down-front
  object:
    shape: cube
    mass: 0.15672430119120473
    friction: 0.9426822110063479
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
    magnitude: 2.5844972725649025
    onset: 0.5
    duration: 1.632962420852791
    rise: 0.2798937810144763
    off_axis_deg: 0.11122173018115467
    tremor: 0.025497334012029277
  - kind: pull
    direction: front
    magnitude: 3.841400161411042
    onset: 2.9329624208527907
    duration: 1.2830201155960075
    rise: 0.31218765055325626
    off_axis_deg: 3.5908674655712525
    tremor: 0.043172397742004404
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.015982536448798
    duration: 1.3119726509618286
    rise: 0.3351149862766034
    off_axis_deg: 9.085201154487773
    tremor: 0.07522880849448998
  label: sequence
  faults: []
- name: cube-sequence-down-up
  object:
    shape: cube
    mass: 0.3303186710468211
    friction: 1.2899159427052442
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
    magnitude: 1.4146677169698045
    onset: 0.5
    duration: 1.323694261052332
    rise: 0.49445155025835796
    off_axis_deg: 16.489890206052554
    tremor: 0.037990470784592494
  - kind: pull
    direction: up
    magnitude: 4.51789263139217
    onset: 2.623694261052332
    duration: 1.64822991489918
    rise: 0.5013240860006376
    off_axis_deg: 0.9907406508979033
    tremor: 0.040866832753662784
  - kind: pull
    direction: back
    magnitude: 2.4572933494405396
    onset: 5.071924175951512
    duration: 1.9087469388127503
    rise: 0.4436125470842305
    off_axis_deg: 5.228234067304351
    tremor: 0.044210271283383305
  label: sequence
  faults: []
- name: cube-sequence-down-twist
  object:
    shape: cube
    mass: 0.07685138801283996
    friction: 0.9388116157816312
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
    magnitude: 4.188276074908755
    onset: 0.5
    duration: 1.7680781738443385
    rise: 0.6657284904668012
    off_axis_deg: 7.454926449325425
    tremor: 0.0463074045646309
  - kind: torque
    axis: roll
    magnitude: 0.024004869636018642
    onset: 3.068078173844339
    duration: 1.071316231993847
    rise: 0.40419227835932187
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.9982645456247288
    onset: 4.939394405838185
    duration: 1.2374013642512178
    rise: 0.27379937739999816
    off_axis_deg: 11.532758352224025
    tremor: 0.06627318255698163
  label: sequence
  faults: []
- name: cube-sequence-down-bump
  object:
    shape: cube
    mass: 0.15611859336571307
    friction: 0.7714780389007446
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
    magnitude: 1.902615167572487
    onset: 0.5
    duration: 1.6256782251414235
    rise: 0.5824616454547947
    off_axis_deg: 15.002552291467959
    tremor: 0.018046894041239502
  - kind: impulse
    direction: down
    magnitude: 3.1953875265956846
    onset: 2.9256782251414233
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.7456782251414236
    duration: 1.3188206366939097
    rise: 0.4786451889032355
    off_axis_deg: 11.06429225470471
    tremor: 0.07218889687086445
  label: sequence
  faults: []
- name: cube-sequence-twist-front
  object:
    shape: cube
    mass: 0.07469478099634161
    friction: 0.8513990350866041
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
    axis: roll
    magnitude: 0.02631831768737708
    onset: 0.5
    duration: 1.2150524574048667
    rise: 0.24383769677553135
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 4.929473704735646
    onset: 2.5150524574048667
    duration: 1.6290056061299132
    rise: 0.6475504917012742
    off_axis_deg: 7.303968666639296
    tremor: 0.03398570161972058
  - kind: pull
    direction: back
    magnitude: 3.804361806282177
    onset: 4.94405806353478
    duration: 1.7228360516899592
    rise: 0.7083606183441764
    off_axis_deg: 4.885668279101061
    tremor: 0.07251052488428754
  label: sequence
  faults: []
- name: cube-sequence-twist-up
  object:
    shape: cube
    mass: 0.24082214436114918
    friction: 1.2225388734685478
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
    magnitude: 0.037900981641870085
    onset: 0.5
    duration: 1.3637221834795206
    rise: 0.419275448403299
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 3.7590613296864213
    onset: 2.6637221834795204
    duration: 1.6920703003335529
    rise: 0.2227941621691497
    off_axis_deg: 17.64313315985147
    tremor: 0.04748657787143093
  - kind: pull
    direction: back
    magnitude: 4.486993511678275
    onset: 5.155792483813073
    duration: 1.4072421004916835
    rise: 0.516028770201665
    off_axis_deg: 13.984414607513767
    tremor: 0.028608693010175736
  label: sequence
  faults: []
- name: cube-sequence-twist-down
  object:
    shape: cube
    mass: 0.16008182597208598
    friction: 1.0749892854026264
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
    axis: roll
    magnitude: 0.03421612543782476
    onset: 0.5
    duration: 1.521824883340629
    rise: 0.5752622294939704
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 3.9232138369982796
    onset: 2.8218248833406285
    duration: 2.1426572982292544
    rise: 0.7148046498986476
    off_axis_deg: 3.1797683023960177
    tremor: 0.04701139959923656
  - kind: pull
    direction: back
    magnitude: 4.574383284296835
    onset: 5.764482181569883
    duration: 1.7188503633507646
    rise: 0.3935552008871535
    off_axis_deg: 0.9127223386978378
    tremor: 0.0028768323116867213
  label: sequence
  faults: []
- name: cube-sequence-twist-bump
  object:
    shape: cube
    mass: 0.2052220501006351
    friction: 1.1218128726368268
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
    magnitude: 0.014033455902125486
    onset: 0.5
    duration: 1.2445016006767213
    rise: 0.27203713960048137
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: impulse
    direction: front
    magnitude: 7.244103501950832
    onset: 2.544501600676721
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0308703901333853
    onset: 3.3645016006767214
    duration: 1.7161735514365408
    rise: 0.2369688826117024
    off_axis_deg: 3.6696820749744763
    tremor: 0.0345543340606869
  label: sequence
  faults: []
- name: cube-sequence-bump-front
  object:
    shape: cube
    mass: 0.1383167066458718
    friction: 1.4122372721409815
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
    magnitude: 3.4356078686235105
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 1.1195795048686925
    onset: 1.32
    duration: 1.9861611440203433
    rise: 0.7330434542291302
    off_axis_deg: 8.809323893677748
    tremor: 0.027294218404823028
  - kind: pull
    direction: back
    magnitude: 3.860710085678892
    onset: 4.106161144020343
    duration: 2.226400624786175
    rise: 0.7593009834575608
    off_axis_deg: 18.03053171547876
    tremor: 0.0028645263672197442
  label: sequence
  faults: []
- name: cube-sequence-bump-up
  object:
    shape: cube
    mass: 0.09478473526769335
    friction: 1.3243750166194646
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
    magnitude: 4.012395044792124
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 1.3415767791413304
    onset: 1.32
    duration: 1.215771504664146
    rise: 0.2636207939605837
    off_axis_deg: 3.2519494343004696
    tremor: 0.01814050073711064
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.3357715046641463
    duration: 1.8630183359762722
    rise: 0.7173944054515471
    off_axis_deg: 6.483721023591329
    tremor: 0.060838941091693084
  label: sequence
  faults: []
- name: cube-sequence-bump-down
  object:
    shape: cube
    mass: 0.06836758359594365
    friction: 1.1604479061222799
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
    magnitude: 7.452793779303918
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 2.0440516070505885
    onset: 1.32
    duration: 1.5751070000481402
    rise: 0.5754208310230068
    off_axis_deg: 3.272625559510347
    tremor: 0.047206169228052375
  - kind: pull
    direction: back
    magnitude: 3.3641826228881837
    onset: 3.6951070000481403
    duration: 1.8572820393119684
    rise: 0.40139660337895244
    off_axis_deg: 15.53491922541422
    tremor: 0.03630281204692005
  label: sequence
  faults: []
- name: cube-sequence-bump-twist
  object:
    shape: cube
    mass: 0.054939068344056596
    friction: 1.0533540406501782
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
    magnitude: 5.33868223186138
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: torque
    axis: pitch
    magnitude: 0.016362113668608024
    onset: 1.32
    duration: 1.4515719756220864
    rise: 0.592857714654635
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.5715719756220867
    duration: 1.719720770408776
    rise: 0.4035188968544069
    off_axis_deg: 3.829473687532876
    tremor: 0.05926595899516486
  label: sequence
  faults: []
- name: cylinder-back-0
  object:
    shape: cylinder
    mass: 0.3587736425487921
    friction: 1.3742557162924314
  sensor_noise: 0.5829798457998037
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
    magnitude: 4.315114392626979
    onset: 0.5
    duration: 1.4757577106179944
    rise: 0.6056991735769691
    off_axis_deg: 1.0672981281990435
    tremor: 0.002964237317756906
  label: back
  faults: []
- name: cylinder-back-1
  object:
    shape: cylinder
    mass: 0.12583258820540194
    friction: 1.4699455201447407
  sensor_noise: 1.3208314904608414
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
    magnitude: 3.1526758875133227
    onset: 0.5
    duration: 1.3927071658596633
    rise: 0.5337385100579446
    off_axis_deg: 16.925671559933214
    tremor: 0.028990016361651768
  label: back
  faults: []
- name: cylinder-back-2
  object:
    shape: cylinder
    mass: 0.33896789757863277
    friction: 0.7473121909549328
  sensor_noise: 0.9567443239911294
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
    magnitude: 2.7590851640957683
    onset: 0.5
    duration: 2.108576348387845
    rise: 0.7778403984641236
    off_axis_deg: 12.659941356243474
    tremor: 0.06628199973873886
  label: back
  faults: []
- name: cylinder-back-3
  object:
    shape: cylinder
    mass: 0.3522348706596038
    friction: 0.5539859217076817
  sensor_noise: 1.518577618120121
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
    magnitude: 1.4592833523121738
    onset: 0.5
    duration: 1.8183160503751705
    rise: 0.5354294307084421
    off_axis_deg: 18.41062691580134
    tremor: 0.008082346532181255
  label: back
  faults: []
- name: cylinder-back-4
  object:
    shape: cylinder
    mass: 0.4032032349478435
    friction: 0.6763941938895127
  sensor_noise: 1.536549419621411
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
    magnitude: 1.4622444160671408
    onset: 0.5
    duration: 1.392232811869582
    rise: 0.346070512432144
    off_axis_deg: 16.094375605217188
    tremor: 0.07220599620795323
  label: back
  faults: []
- name: cylinder-back-5
  object:
    shape: cylinder
    mass: 0.4496916422325409
    friction: 0.8006490540085679
  sensor_noise: 0.8859753659449368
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
    magnitude: 1.5583818061519805
    onset: 0.5
    duration: 1.4031632426052583
    rise: 0.5465614639851261
    off_axis_deg: 5.065842014135066
    tremor: 0.001146624482569747
  label: back
  faults: []
- name: cylinder-back-6
  object:
    shape: cylinder
    mass: 0.3159802150971383
    friction: 1.440049605609285
  sensor_noise: 0.7506538321767476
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
    magnitude: 2.6965495815245992
    onset: 0.5
    duration: 1.8394236337729752
    rise: 0.3528207760329396
    off_axis_deg: 3.500268895377814
    tremor: 0.054465166025112914
  label: back
  faults: []
- name: cylinder-back-7
  object:
    shape: cylinder
    mass: 0.22251400833625512
    friction: 1.4493233419336464
  sensor_noise: 1.9664375985010807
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
    magnitude: 1.3977233376440052
    onset: 0.5
    duration: 2.031005166160442
    rise: 0.5492567244207168
    off_axis_deg: 7.177983054122068
    tremor: 0.04191971511150209
  label: back
  faults: []
- name: cylinder-back-8
  object:
    shape: cylinder
    mass: 0.27370833601444
    friction: 0.9682802340245571
  sensor_noise: 0.9217133859887028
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
    magnitude: 1.6617291138849515
    onset: 0.5
    duration: 1.461016916172793
    rise: 0.6068595776196153
    off_axis_deg: 0.17816594852392953
    tremor: 0.002993636728863063
  label: back
  faults: []
- name: cylinder-back-9
  object:
    shape: cylinder
    mass: 0.3216340660263251
    friction: 1.2785785818256081
  sensor_noise: 0.7519762607622996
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
    magnitude: 1.3034723999979745
    onset: 0.5
    duration: 1.529044344354458
    rise: 0.22846012623866893
    off_axis_deg: 15.63727820021451
    tremor: 0.001329412729105055
  label: back
  faults: []
- name: cylinder-back-10
  object:
    shape: cylinder
    mass: 0.09198933257658748
    friction: 1.1531807937161047
  sensor_noise: 1.3952329325655504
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
    magnitude: 1.3215772988076835
    onset: 0.5
    duration: 1.7545390379666679
    rise: 0.2950559528960993
    off_axis_deg: 13.238787142384014
    tremor: 0.07115524469771653
  label: back
  faults: []
- name: cylinder-back-11
  object:
    shape: cylinder
    mass: 0.2486260652869221
    friction: 0.8779950515103699
  sensor_noise: 0.7440096993060326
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
    magnitude: 3.2837197712414086
    onset: 0.5
    duration: 1.109177410233322
    rise: 0.2728532815013611
    off_axis_deg: 9.496377840593128
    tremor: 0.057796788415969184
  label: back
  faults: []
- name: cylinder-back-12
  object:
    shape: cylinder
    mass: 0.10306769079177897
    friction: 0.5991305264565759
  sensor_noise: 1.1798868202958173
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
    magnitude: 1.0008942398338254
    onset: 0.5
    duration: 1.9776116655660352
    rise: 0.544461287189729
    off_axis_deg: 7.798341885485143
    tremor: 0.04752966777495882
  label: back
  faults: []
- name: cylinder-back-13
  object:
    shape: cylinder
    mass: 0.486740786211087
    friction: 0.7769597727054322
  sensor_noise: 1.5133312273072352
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
    magnitude: 1.9888561172223236
    onset: 0.5
    duration: 2.0015488512810538
    rise: 0.5767453095207516
    off_axis_deg: 15.85346797018116
    tremor: 0.017121236877760664
  label: back
  faults: []
- name: cylinder-back-14
  object:
    shape: cylinder
    mass: 0.07498449555790981
    friction: 0.5462967417534994
  sensor_noise: 1.3170933631049955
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
    magnitude: 1.9204106965977217
    onset: 0.5
    duration: 1.2529030936807408
    rise: 0.20464736465391747
    off_axis_deg: 1.51913273953441
    tremor: 0.07661659816255201
  label: back
  faults: []
- name: cylinder-back-15
  object:
    shape: cylinder
    mass: 0.43105081873297474
    friction: 0.5100107665269668
  sensor_noise: 0.7768361267896077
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
    magnitude: 2.236755143874557
    onset: 0.5
    duration: 1.4801731192265917
    rise: 0.576334004414198
    off_axis_deg: 14.986405847207712
    tremor: 0.010999740701604343
  label: back
  faults: []
- name: cylinder-back-16
  object:
    shape: cylinder
    mass: 0.32041030758531636
    friction: 0.7480803235587916
  sensor_noise: 0.6456684703167672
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
    magnitude: 1.2612731016358558
    onset: 0.5
    duration: 1.9741043142423464
    rise: 0.7145830284164487
    off_axis_deg: 8.478898527205343
    tremor: 0.017233127708932035
  label: back
  faults: []
- name: cylinder-back-17
  object:
    shape: cylinder
    mass: 0.43865140861607116
    friction: 1.028022120518643
  sensor_noise: 1.6165683604962555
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
    magnitude: 2.738858588104678
    onset: 0.5
    duration: 1.7176313799327423
    rise: 0.35636591013473207
    off_axis_deg: 3.0825776145192485
    tremor: 0.021779524603934116
  label: back
  faults: []
- name: cylinder-back-18
  object:
    shape: cylinder
    mass: 0.49107599505806465
    friction: 0.7973829065105437
  sensor_noise: 0.8327330311522287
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
    magnitude: 1.7079840820086436
    onset: 0.5
    duration: 1.6547045436650412
    rise: 0.6338018880746081
    off_axis_deg: 14.841138055205011
    tremor: 0.023689178800150153
  label: back
  faults: []
- name: cylinder-back-19
  object:
    shape: cylinder
    mass: 0.36926315092641937
    friction: 1.0637899428771855
  sensor_noise: 1.7305403782065985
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
    magnitude: 4.675677199817359
    onset: 0.5
    duration: 2.009219006911822
    rise: 0.7289051118015839
    off_axis_deg: 15.22055872004094
    tremor: 0.0169444070116292
  label: back
  faults: []
- name: cylinder-back-20
  object:
    shape: cylinder
    mass: 0.2684831243082572
    friction: 1.2778822275554862
  sensor_noise: 1.4534621714034386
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
    magnitude: 3.7787867455209545
    onset: 0.5
    duration: 2.037200204546295
    rise: 0.6009853442597699
    off_axis_deg: 12.404518225877922
    tremor: 0.03942399545547658
  label: back
  faults: []
- name: cylinder-back-21
  object:
    shape: cylinder
    mass: 0.06292224645248135
    friction: 1.0954578959575665
  sensor_noise: 1.0899352418964616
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
    magnitude: 1.7979216294843643
    onset: 0.5
    duration: 1.4366759315378546
    rise: 0.20177486273506162
    off_axis_deg: 4.923209898445915
    tremor: 0.05575884952620865
  label: back
  faults: []
- name: cylinder-back-22
  object:
    shape: cylinder
    mass: 0.25597586299251146
    friction: 1.286151843369442
  sensor_noise: 0.6186994786069528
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
    magnitude: 2.793178057322589
    onset: 0.5
    duration: 1.6350956298666177
    rise: 0.26871417434384315
    off_axis_deg: 17.430184000894165
    tremor: 0.031721612009114455
  label: back
  faults: []
- name: cylinder-back-23
  object:
    shape: cylinder
    mass: 0.2917441866713493
    friction: 1.3311173748536766
  sensor_noise: 1.9457927548452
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
    magnitude: 3.1827395995260312
    onset: 0.5
    duration: 2.0032993542977495
    rise: 0.693906288561198
    off_axis_deg: 14.10134385053282
    tremor: 0.0126672073323682
  label: back
  faults: []
- name: cylinder-front-0
  object:
    shape: cylinder
    mass: 0.3619844467289039
    friction: 0.6572458049396014
  sensor_noise: 1.1706474650345906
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
    magnitude: 4.272001314956995
    onset: 0.5
    duration: 1.8896140233600982
    rise: 0.4549825722416352
    off_axis_deg: 9.740867067910525
    tremor: 0.03282609153466723
  label: front
  faults: []
- name: cylinder-front-1
  object:
    shape: cylinder
    mass: 0.3709001783432005
    friction: 0.7426191432983934
  sensor_noise: 0.5942762542123937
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
    magnitude: 1.8467886402348244
    onset: 0.5
    duration: 1.3008035666801232
    rise: 0.46386121605812963
    off_axis_deg: 5.374336775816904
    tremor: 0.07036119494521308
  label: front
  faults: []
- name: cylinder-front-2
  object:
    shape: cylinder
    mass: 0.21288412454397404
    friction: 1.0609215384385404
  sensor_noise: 0.9214515850245646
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
    magnitude: 4.745280446463397
    onset: 0.5
    duration: 1.7957412876077519
    rise: 0.42156973154652044
    off_axis_deg: 13.37217950008075
    tremor: 0.040867007076676266
  label: front
  faults: []
- name: cylinder-front-3
  object:
    shape: cylinder
    mass: 0.3658559753554518
    friction: 1.144694164785064
  sensor_noise: 1.9507265604546422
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
    magnitude: 3.223579439676366
    onset: 0.5
    duration: 1.9680525014484234
    rise: 0.7651705310152703
    off_axis_deg: 8.23205715496011
    tremor: 0.07458192523217007
  label: front
  faults: []
- name: cylinder-front-4
  object:
    shape: cylinder
    mass: 0.2083013761476264
    friction: 0.7426660562986205
  sensor_noise: 1.7961978595141577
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
    magnitude: 3.7252552397144356
    onset: 0.5
    duration: 1.8486234673922262
    rise: 0.5002571436561553
    off_axis_deg: 16.290860822406273
    tremor: 0.07461043305360447
  label: front
  faults: []
- name: cylinder-front-5
  object:
    shape: cylinder
    mass: 0.3670143484760216
    friction: 0.6576869063944397
  sensor_noise: 1.9040933158708013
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
    magnitude: 3.928489815492997
    onset: 0.5
    duration: 1.7181904707759812
    rise: 0.36288746126492266
    off_axis_deg: 9.47343635308717
    tremor: 0.04043168505370504
  label: front
  faults: []
- name: cylinder-front-6
  object:
    shape: cylinder
    mass: 0.15116533600599608
    friction: 0.729059855181333
  sensor_noise: 1.5661221991937444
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
    magnitude: 3.239621874122213
    onset: 0.5
    duration: 1.8856526058546095
    rise: 0.6574775767846317
    off_axis_deg: 19.00124444397452
    tremor: 0.011969692497349653
  label: front
  faults: []
- name: cylinder-front-7
  object:
    shape: cylinder
    mass: 0.2561375875767845
    friction: 1.4672940185144658
  sensor_noise: 0.7323609542718459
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
    magnitude: 3.872784662899984
    onset: 0.5
    duration: 2.1801566876161766
    rise: 0.7874329936053222
    off_axis_deg: 14.123053765748876
    tremor: 0.022189737479479527
  label: front
  faults: []
- name: cylinder-front-8
  object:
    shape: cylinder
    mass: 0.12061910567831481
    friction: 1.0692283863963845
  sensor_noise: 1.8152781449026363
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
    magnitude: 4.44659331193799
    onset: 0.5
    duration: 1.2030573390981192
    rise: 0.3667695482186052
    off_axis_deg: 7.402373328330494
    tremor: 0.05640092011760052
  label: front
  faults: []
- name: cylinder-front-9
  object:
    shape: cylinder
    mass: 0.0685173316302079
    friction: 1.0599982266819956
  sensor_noise: 1.980444977701698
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
    magnitude: 1.0964964320720285
    onset: 0.5
    duration: 1.6647550031638694
    rise: 0.25418898008864055
    off_axis_deg: 16.78233264655196
    tremor: 0.004267775878804656
  label: front
  faults: []
- name: cylinder-front-10
  object:
    shape: cylinder
    mass: 0.36819237549513467
    friction: 0.9016974934619526
  sensor_noise: 0.5154850069362242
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
    magnitude: 1.9042186795075704
    onset: 0.5
    duration: 1.7912696808424966
    rise: 0.7861191008698578
    off_axis_deg: 2.707402001232524
    tremor: 0.02974430636612005
  label: front
  faults: []
- name: cylinder-front-11
  object:
    shape: cylinder
    mass: 0.38280094041767604
    friction: 0.7575909894205931
  sensor_noise: 1.4423961196637902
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
    magnitude: 3.9013012735095565
    onset: 0.5
    duration: 1.650504497758038
    rise: 0.7452816617553055
    off_axis_deg: 5.510657653021401
    tremor: 0.03295554801693343
  label: front
  faults: []
- name: cylinder-front-12
  object:
    shape: cylinder
    mass: 0.33338152416440187
    friction: 1.3530254727099122
  sensor_noise: 1.2323263160577058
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
    magnitude: 4.383853595066473
    onset: 0.5
    duration: 1.3626276465589955
    rise: 0.4021413655767642
    off_axis_deg: 16.847085395249668
    tremor: 0.07774091928516523
  label: front
  faults: []
- name: cylinder-front-13
  object:
    shape: cylinder
    mass: 0.28285289425993676
    friction: 1.1973619546977639
  sensor_noise: 0.6704625832745922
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
    magnitude: 4.211039987694619
    onset: 0.5
    duration: 1.4796311994183167
    rise: 0.5162749571581424
    off_axis_deg: 14.160754688081088
    tremor: 0.04407812680541452
  label: front
  faults: []
- name: cylinder-front-14
  object:
    shape: cylinder
    mass: 0.4813760601076649
    friction: 1.3565061491710226
  sensor_noise: 0.8983619520933999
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
    magnitude: 3.0962028008752815
    onset: 0.5
    duration: 1.1958650804564976
    rise: 0.2770881610134148
    off_axis_deg: 2.7612148426954697
    tremor: 0.051434178933260945
  label: front
  faults: []
- name: cylinder-front-15
  object:
    shape: cylinder
    mass: 0.21345874024762151
    friction: 1.186357692782532
  sensor_noise: 0.9542909809287081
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
    magnitude: 3.2681345869862293
    onset: 0.5
    duration: 1.2256898295879208
    rise: 0.2662850398889516
    off_axis_deg: 18.259066913498373
    tremor: 0.01581721113821203
  label: front
  faults: []
- name: cylinder-front-16
  object:
    shape: cylinder
    mass: 0.1879131815240374
    friction: 0.7807446964263518
  sensor_noise: 0.8999373808718127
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
    magnitude: 3.776285100095777
    onset: 0.5
    duration: 1.8327965411987495
    rise: 0.781244108916145
    off_axis_deg: 3.3123958967120726
    tremor: 0.07310436071540603
  label: front
  faults: []
- name: cylinder-front-17
  object:
    shape: cylinder
    mass: 0.3663623155200522
    friction: 1.4024752896001875
  sensor_noise: 1.8966815973485904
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
    magnitude: 4.79919465024917
    onset: 0.5
    duration: 1.5246637756835104
    rise: 0.3030792126217768
    off_axis_deg: 4.346876537360737
    tremor: 0.03476097298166785
  label: front
  faults: []
- name: cylinder-front-18
  object:
    shape: cylinder
    mass: 0.22926801860724594
    friction: 1.3127957385378255
  sensor_noise: 1.7409267544117375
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
    magnitude: 4.366269828986803
    onset: 0.5
    duration: 2.0227998530561706
    rise: 0.56004368284078
    off_axis_deg: 15.551224082494596
    tremor: 0.04966233979197908
  label: front
  faults: []
- name: cylinder-front-19
  object:
    shape: cylinder
    mass: 0.48696350050992165
    friction: 1.3009653351775265
  sensor_noise: 0.7185449007064904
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
    magnitude: 4.923554226973896
    onset: 0.5
    duration: 2.0595114907133074
    rise: 0.6800950158773919
    off_axis_deg: 6.0124972063043725
    tremor: 0.027026285142742506
  label: front
  faults: []
- name: cylinder-front-20
  object:
    shape: cylinder
    mass: 0.3465008467504992
    friction: 1.2431252855984112
  sensor_noise: 1.5068219809394632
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
    magnitude: 4.262189913977778
    onset: 0.5
    duration: 1.2299576736931557
    rise: 0.35880588532546454
    off_axis_deg: 3.9909825165296064
    tremor: 0.03823928275880549
  label: front
  faults: []
- name: cylinder-front-21
  object:
    shape: cylinder
    mass: 0.21695663925155878
    friction: 1.3447265558440669
  sensor_noise: 0.6011441386775473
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
    magnitude: 3.7690480462569984
    onset: 0.5
    duration: 1.4597770683455353
    rise: 0.2885591811238054
    off_axis_deg: 1.6908756113471646
    tremor: 0.06024947371264688
  label: front
  faults: []
- name: cylinder-front-22
  object:
    shape: cylinder
    mass: 0.44262291426683364
    friction: 1.430874357349801
  sensor_noise: 1.1538209868668081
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
    magnitude: 2.5802067943832436
    onset: 0.5
    duration: 1.546585223415021
    rise: 0.5848602085595878
    off_axis_deg: 5.97128418679347
    tremor: 0.014223401389485009
  label: front
  faults: []
- name: cylinder-front-23
  object:
    shape: cylinder
    mass: 0.4411335556043643
    friction: 1.1054412437346888
  sensor_noise: 0.6388797634001728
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
    magnitude: 4.439804467719781
    onset: 0.5
    duration: 1.6700919884410084
    rise: 0.5586307572022182
    off_axis_deg: 16.497243836592723
    tremor: 0.007228685433694731
  label: front
  faults: []
- name: cylinder-up-0
  object:
    shape: cylinder
    mass: 0.19803193255851398
    friction: 1.4902746331988401
  sensor_noise: 1.7235439134365893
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
    magnitude: 2.138475209918874
    onset: 0.5
    duration: 1.9643711070717962
    rise: 0.6190264713346023
    off_axis_deg: 13.613092294869414
    tremor: 0.05314210134663794
  label: up
  faults: []
- name: cylinder-up-1
  object:
    shape: cylinder
    mass: 0.3972105009262659
    friction: 0.6320294652958369
  sensor_noise: 1.789605372429369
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
    magnitude: 1.2370205993017533
    onset: 0.5
    duration: 1.9364869972795076
    rise: 0.6433096430158471
    off_axis_deg: 11.170611484713241
    tremor: 0.023960005721965355
  label: up
  faults: []
- name: cylinder-up-2
  object:
    shape: cylinder
    mass: 0.4492270669126376
    friction: 1.2117555199932886
  sensor_noise: 1.6444903538358733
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
    magnitude: 3.3678401144794567
    onset: 0.5
    duration: 1.9072189362187755
    rise: 0.7278399253982633
    off_axis_deg: 8.902825323146589
    tremor: 0.031627248862154886
  label: up
  faults: []
- name: cylinder-up-3
  object:
    shape: cylinder
    mass: 0.35670060394942515
    friction: 1.3216482530231388
  sensor_noise: 1.032857386732539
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
    magnitude: 3.804608945791245
    onset: 0.5
    duration: 1.7634344324794917
    rise: 0.45323319993960864
    off_axis_deg: 1.382782731381118
    tremor: 0.009624459379738513
  label: up
  faults: []
- name: cylinder-up-4
  object:
    shape: cylinder
    mass: 0.3984791430041103
    friction: 1.1530614491417301
  sensor_noise: 0.5091469890278639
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
    magnitude: 4.745579076763583
    onset: 0.5
    duration: 1.5670053974391562
    rise: 0.3474406121260888
    off_axis_deg: 12.04808505655313
    tremor: 0.029661626922837643
  label: up
  faults: []
- name: cylinder-up-5
  object:
    shape: cylinder
    mass: 0.3353631733735948
    friction: 0.5521496564527938
  sensor_noise: 1.6048493481779509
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
    magnitude: 4.139640275441066
    onset: 0.5
    duration: 1.4869646547083115
    rise: 0.5421507934560632
    off_axis_deg: 4.248167278913777
    tremor: 0.016598793218950067
  label: up
  faults: []
- name: cylinder-up-6
  object:
    shape: cylinder
    mass: 0.37970977139153755
    friction: 1.018345536533614
  sensor_noise: 0.737388203883067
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
    magnitude: 3.656694661895153
    onset: 0.5
    duration: 1.0322645116849558
    rise: 0.2297770488970354
    off_axis_deg: 18.460844790620868
    tremor: 0.027500095857865912
  label: up
  faults: []
- name: cylinder-up-7
  object:
    shape: cylinder
    mass: 0.23217810351717844
    friction: 0.588709678118256
  sensor_noise: 0.8047534909895591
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
    magnitude: 3.9991790622996275
    onset: 0.5
    duration: 1.1497776523457848
    rise: 0.30685639918869
    off_axis_deg: 5.440327095237039
    tremor: 0.01905364820970597
  label: up
  faults: []
- name: cylinder-up-8
  object:
    shape: cylinder
    mass: 0.1364316462596028
    friction: 0.6142102354000476
  sensor_noise: 1.683436860261399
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
    magnitude: 1.6192247457953783
    onset: 0.5
    duration: 1.4853303836512668
    rise: 0.2120128890538517
    off_axis_deg: 2.7818698646840567
    tremor: 0.03068024188837053
  label: up
  faults: []
- name: cylinder-up-9
  object:
    shape: cylinder
    mass: 0.4715072334696486
    friction: 0.892992374972691
  sensor_noise: 1.2365556319545015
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
    magnitude: 3.233485667451243
    onset: 0.5
    duration: 1.3006803899307284
    rise: 0.23510678448563344
    off_axis_deg: 16.782354513764478
    tremor: 0.05608055395264494
  label: up
  faults: []
- name: cylinder-up-10
  object:
    shape: cylinder
    mass: 0.07449214872028577
    friction: 1.4302916224040916
  sensor_noise: 1.5853070934744906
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
    magnitude: 1.8493505150967078
    onset: 0.5
    duration: 1.4174467256624785
    rise: 0.37357807587807546
    off_axis_deg: 7.974352932700619
    tremor: 0.07692640131390728
  label: up
  faults: []
- name: cylinder-up-11
  object:
    shape: cylinder
    mass: 0.4997754178944904
    friction: 1.4310745831392309
  sensor_noise: 1.1528103281912307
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
    magnitude: 2.646040062877916
    onset: 0.5
    duration: 1.4283712906718602
    rise: 0.303537948573137
    off_axis_deg: 16.606938282045213
    tremor: 0.0416729269175267
  label: up
  faults: []
- name: cylinder-up-12
  object:
    shape: cylinder
    mass: 0.1671298845346866
    friction: 0.5764659902266185
  sensor_noise: 0.8737345460779421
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
    magnitude: 2.2785315943924287
    onset: 0.5
    duration: 1.5775688993901018
    rise: 0.4636455502786812
    off_axis_deg: 13.093893040548572
    tremor: 0.005710794890256068
  label: up
  faults: []
- name: cylinder-up-13
  object:
    shape: cylinder
    mass: 0.15136992448046097
    friction: 0.9111333898722287
  sensor_noise: 1.496636437530084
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
    magnitude: 1.8020512959495862
    onset: 0.5
    duration: 1.4212314893830549
    rise: 0.4923532668109751
    off_axis_deg: 12.810664213527495
    tremor: 0.028372717059564262
  label: up
  faults: []
- name: cylinder-up-14
  object:
    shape: cylinder
    mass: 0.42675772330982426
    friction: 0.805758222842234
  sensor_noise: 1.9466492938212778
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
    magnitude: 4.991564680403837
    onset: 0.5
    duration: 1.7858043426482575
    rise: 0.38010725895180486
    off_axis_deg: 16.08953440942221
    tremor: 0.06944810031683708
  label: up
  faults: []
- name: cylinder-up-15
  object:
    shape: cylinder
    mass: 0.32351416672070066
    friction: 1.231858072326036
  sensor_noise: 1.5360324980575915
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
    magnitude: 3.7104203937079037
    onset: 0.5
    duration: 1.9446325130291706
    rise: 0.46212138595450897
    off_axis_deg: 3.40457476750212
    tremor: 0.004642497089575537
  label: up
  faults: []
- name: cylinder-up-16
  object:
    shape: cylinder
    mass: 0.37768673790523477
    friction: 0.8838317159324712
  sensor_noise: 1.5351236414664686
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
    magnitude: 4.348177638193884
    onset: 0.5
    duration: 1.4811404475870478
    rise: 0.3157617717148332
    off_axis_deg: 17.799683830327034
    tremor: 0.057328393054087635
  label: up
  faults: []
- name: cylinder-up-17
  object:
    shape: cylinder
    mass: 0.3179166780978923
    friction: 0.5765370749641078
  sensor_noise: 1.032606748582188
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
    magnitude: 4.853574064814955
    onset: 0.5
    duration: 1.984996127644051
    rise: 0.5359492380149333
    off_axis_deg: 17.606402339755483
    tremor: 0.01099779601285901
  label: up
  faults: []
- name: cylinder-up-18
  object:
    shape: cylinder
    mass: 0.08819242648884115
    friction: 1.442383604646926
  sensor_noise: 0.6815689799385436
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
    magnitude: 3.908852517966455
    onset: 0.5
    duration: 1.4290499821999672
    rise: 0.39661634582485084
    off_axis_deg: 17.76890241544075
    tremor: 0.0077265345249165306
  label: up
  faults: []
- name: cylinder-up-19
  object:
    shape: cylinder
    mass: 0.21650143572315422
    friction: 1.079091244331579
  sensor_noise: 1.6868817213480716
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
    magnitude: 4.710212827471239
    onset: 0.5
    duration: 1.5694910774860125
    rise: 0.5534877892662391
    off_axis_deg: 14.453811544321562
    tremor: 0.03794833493866687
  label: up
  faults: []
- name: cylinder-up-20
  object:
    shape: cylinder
    mass: 0.1242720742196417
    friction: 0.6414878956187036
  sensor_noise: 0.6088457330690654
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
    magnitude: 1.1327495943396904
    onset: 0.5
    duration: 1.8735781945911674
    rise: 0.7264417812003687
    off_axis_deg: 5.5166928894920275
    tremor: 0.021820743385745765
  label: up
  faults: []
- name: cylinder-up-21
  object:
    shape: cylinder
    mass: 0.18592622519429802
    friction: 1.0979495728040325
  sensor_noise: 1.3377679856016478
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
    magnitude: 4.090902832854875
    onset: 0.5
    duration: 1.5832278405661921
    rise: 0.7150660272183853
    off_axis_deg: 8.100603854777194
    tremor: 0.016970227597326647
  label: up
  faults: []
- name: cylinder-up-22
  object:
    shape: cylinder
    mass: 0.33943918859925404
    friction: 1.41701893949484
  sensor_noise: 1.0770011275469002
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
    magnitude: 2.986480476451012
    onset: 0.5
    duration: 1.5605150626225293
    rise: 0.5387362328021894
    off_axis_deg: 12.808946792116389
    tremor: 0.0086865357747285
  label: up
  faults: []
- name: cylinder-up-23
  object:
    shape: cylinder
    mass: 0.45873383589829764
    friction: 0.6184663548482146
  sensor_noise: 0.909260075578552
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
    magnitude: 3.613267733404124
    onset: 0.5
    duration: 1.8055976794240007
    rise: 0.33900810638752765
    off_axis_deg: 1.444861675230329
    tremor: 0.019221448518169745
  label: up
  faults: []
- name: cylinder-down-0
  object:
    shape: cylinder
    mass: 0.21594717507964772
    friction: 0.8375188451308392
  sensor_noise: 1.1797719243102687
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
    magnitude: 1.9321867285913004
    onset: 0.5
    duration: 1.450300645999262
    rise: 0.4030821268846
    off_axis_deg: 17.887397882939194
    tremor: 0.012562087159764302
  label: down
  faults: []
- name: cylinder-down-1
  object:
    shape: cylinder
    mass: 0.31433161273596577
    friction: 1.3501502739232394
  sensor_noise: 0.9786962219985966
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
    magnitude: 1.1842768280014426
    onset: 0.5
    duration: 1.2630829384667708
    rise: 0.3444147675885104
    off_axis_deg: 2.6581301300965254
    tremor: 0.07786997463295817
  label: down
  faults: []
- name: cylinder-down-2
  object:
    shape: cylinder
    mass: 0.15999628277427402
    friction: 1.1048125770713295
  sensor_noise: 0.824041609696846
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
    magnitude: 4.592711256156141
    onset: 0.5
    duration: 2.0313527047856237
    rise: 0.565669297641318
    off_axis_deg: 9.30510110675382
    tremor: 0.031987484411833834
  label: down
  faults: []
- name: cylinder-down-3
  object:
    shape: cylinder
    mass: 0.21164342597780927
    friction: 1.2489745241962824
  sensor_noise: 1.1951956063338076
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
    magnitude: 4.444691611876388
    onset: 0.5
    duration: 2.003860008767821
    rise: 0.7907729528178973
    off_axis_deg: 10.64454545252257
    tremor: 0.0341070030484447
  label: down
  faults: []
- name: cylinder-down-4
  object:
    shape: cylinder
    mass: 0.1317557091831417
    friction: 0.6538766962386511
  sensor_noise: 1.3403079949060097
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
    magnitude: 1.9350383113612852
    onset: 0.5
    duration: 1.8242842926854497
    rise: 0.6917218639912496
    off_axis_deg: 1.5540280855113497
    tremor: 0.03448948933568019
  label: down
  faults: []
- name: cylinder-down-5
  object:
    shape: cylinder
    mass: 0.44936097910139644
    friction: 0.5413582742110031
  sensor_noise: 1.3388402846647363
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
    magnitude: 1.0722642253649717
    onset: 0.5
    duration: 1.5961203585157073
    rise: 0.28935019419180674
    off_axis_deg: 13.120117470635419
    tremor: 0.00337897619471093
  label: down
  faults: []
- name: cylinder-down-6
  object:
    shape: cylinder
    mass: 0.07665553986875862
    friction: 0.8662935099859803
  sensor_noise: 1.5582756483993498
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
    magnitude: 3.736677671322205
    onset: 0.5
    duration: 2.1451217548343
    rise: 0.7661868706491228
    off_axis_deg: 4.1676962408066505
    tremor: 0.002384602225849166
  label: down
  faults: []
- name: cylinder-down-7
  object:
    shape: cylinder
    mass: 0.4667974578137539
    friction: 1.4754564021342835
  sensor_noise: 0.6042191391161604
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
    magnitude: 1.8095769783117102
    onset: 0.5
    duration: 1.8071336807836054
    rise: 0.3234885534927333
    off_axis_deg: 7.25239245284905
    tremor: 0.04805291580925552
  label: down
  faults: []
- name: cylinder-down-8
  object:
    shape: cylinder
    mass: 0.200987923507349
    friction: 0.5235544104538941
  sensor_noise: 1.7189829973237531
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
    magnitude: 1.2907906403554232
    onset: 0.5
    duration: 1.567712690111145
    rise: 0.5858749368292693
    off_axis_deg: 16.43814937572581
    tremor: 0.0004002054270222288
  label: down
  faults: []
- name: cylinder-down-9
  object:
    shape: cylinder
    mass: 0.1464213137436354
    friction: 0.7994504269730756
  sensor_noise: 0.6815704079785896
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
    magnitude: 4.140815739704635
    onset: 0.5
    duration: 1.984448291499639
    rise: 0.5585932181011544
    off_axis_deg: 3.898026268487691
    tremor: 0.04192092145435745
  label: down
  faults: []
- name: cylinder-down-10
  object:
    shape: cylinder
    mass: 0.15441369741126618
    friction: 1.4646650984161425
  sensor_noise: 1.8689752213414725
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
    magnitude: 3.4913976060396044
    onset: 0.5
    duration: 1.608360936735089
    rise: 0.366818035807489
    off_axis_deg: 3.450120720754779
    tremor: 0.05405673814502107
  label: down
  faults: []
- name: cylinder-down-11
  object:
    shape: cylinder
    mass: 0.1964734065890124
    friction: 0.5685908294360336
  sensor_noise: 1.2505282012989203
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
    magnitude: 3.4080851287902303
    onset: 0.5
    duration: 1.7706501869446312
    rise: 0.4419730539945276
    off_axis_deg: 1.5812727939417903
    tremor: 0.05074074590727225
  label: down
  faults: []
- name: cylinder-down-12
  object:
    shape: cylinder
    mass: 0.1843171116437502
    friction: 0.5630941752832389
  sensor_noise: 0.7527328185055888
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
    magnitude: 3.1768874187577185
    onset: 0.5
    duration: 1.5101724916635113
    rise: 0.6410123412212713
    off_axis_deg: 16.539995502026446
    tremor: 0.030849734564861987
  label: down
  faults: []
- name: cylinder-down-13
  object:
    shape: cylinder
    mass: 0.056743242948071176
    friction: 0.9767674520005245
  sensor_noise: 1.270006358024395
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
    magnitude: 2.789317103866311
    onset: 0.5
    duration: 1.4554900496419003
    rise: 0.3559224245853285
    off_axis_deg: 0.2188523548662369
    tremor: 0.07370338024761926
  label: down
  faults: []
- name: cylinder-down-14
  object:
    shape: cylinder
    mass: 0.3610143927829129
    friction: 0.8415165753952334
  sensor_noise: 1.816549389328132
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
    magnitude: 2.1728074574049843
    onset: 0.5
    duration: 1.6772280461423557
    rise: 0.5746939581945496
    off_axis_deg: 15.336314967344158
    tremor: 0.055579216390484486
  label: down
  faults: []
- name: cylinder-down-15
  object:
    shape: cylinder
    mass: 0.29492796922086484
    friction: 1.0741849756560367
  sensor_noise: 1.5358629978683909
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
    magnitude: 2.576716438710611
    onset: 0.5
    duration: 1.4838535106965554
    rise: 0.5928523208276486
    off_axis_deg: 8.550513159442904
    tremor: 0.0022266305718254566
  label: down
  faults: []
- name: cylinder-down-16
  object:
    shape: cylinder
    mass: 0.4822745654975579
    friction: 1.4181831953826638
  sensor_noise: 0.5071556097447626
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
    magnitude: 3.552640078838693
    onset: 0.5
    duration: 1.4367481952777261
    rise: 0.4225599774751717
    off_axis_deg: 13.440895766302907
    tremor: 0.03281606471344862
  label: down
  faults: []
- name: cylinder-down-17
  object:
    shape: cylinder
    mass: 0.47716879305662485
    friction: 1.396257469624886
  sensor_noise: 0.920440174351062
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
    magnitude: 1.4356526839307553
    onset: 0.5
    duration: 1.0692774813774257
    rise: 0.20184581786091915
    off_axis_deg: 2.5317226067231458
    tremor: 0.03260795240871205
  label: down
  faults: []
- name: cylinder-down-18
  object:
    shape: cylinder
    mass: 0.22623919428328654
    friction: 0.853542810255844
  sensor_noise: 1.6961722960073038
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
    magnitude: 4.5402408129802
    onset: 0.5
    duration: 1.7570243265661791
    rise: 0.4651764693005818
    off_axis_deg: 2.4441293936430264
    tremor: 0.04296974859327422
  label: down
  faults: []
- name: cylinder-down-19
  object:
    shape: cylinder
    mass: 0.2739244289301112
    friction: 0.5570973238723123
  sensor_noise: 1.4471683076326856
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
    magnitude: 2.0072189069712834
    onset: 0.5
    duration: 1.558346108569582
    rise: 0.49830664863452956
    off_axis_deg: 19.84540742460658
    tremor: 0.06848351824077718
  label: down
  faults: []
- name: cylinder-down-20
  object:
    shape: cylinder
    mass: 0.1403861305307197
    friction: 0.6982777723837985
  sensor_noise: 1.1488661526282749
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
    magnitude: 2.0507020918269117
    onset: 0.5
    duration: 1.4329223984886124
    rise: 0.4890547757530264
    off_axis_deg: 17.84957571827943
    tremor: 0.03525529391994802
  label: down
  faults: []
- name: cylinder-down-21
  object:
    shape: cylinder
    mass: 0.23396135314432887
    friction: 0.7659062416763422
  sensor_noise: 1.4388865889388747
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
    magnitude: 2.5710006038289857
    onset: 0.5
    duration: 1.8571422032112583
    rise: 0.38750397512525653
    off_axis_deg: 4.017341928162381
    tremor: 0.07383066410074461
  label: down
  faults: []
- name: cylinder-down-22
  object:
    shape: cylinder
    mass: 0.41992573866318117
    friction: 0.5776780147007834
  sensor_noise: 1.3067433231765924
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
    magnitude: 4.584545681757131
    onset: 0.5
    duration: 1.3909462038777856
    rise: 0.22119548201161027
    off_axis_deg: 2.629581293614376
    tremor: 0.005494827499109212
  label: down
  faults: []
- name: cylinder-down-23
  object:
    shape: cylinder
    mass: 0.3090080511376371
    friction: 1.29877659444861
  sensor_noise: 1.9963806279074965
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
    magnitude: 1.662810283841344
    onset: 0.5
    duration: 1.846374887060959
    rise: 0.41651639938410145
    off_axis_deg: 12.558622856605556
    tremor: 0.037046483412469175
  label: down
  faults: []
- name: cylinder-joint_grasp-0
  object:
    shape: cylinder
    mass: 0.060702808681639624
    friction: 1.4200580343645206
  sensor_noise: 0.5615702356397607
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.12818770877344132
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08882092654484065
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-1
  object:
    shape: cylinder
    mass: 0.49540975489457884
    friction: 1.4726463952524098
  sensor_noise: 1.2061375885880592
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2782309648613699
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09540655843239129
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-2
  object:
    shape: cylinder
    mass: 0.0922914341016543
    friction: 0.6368885399229247
  sensor_noise: 0.9081431278360745
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.45742922765277316
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.029719787166854104
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-3
  object:
    shape: cylinder
    mass: 0.2540410330722599
    friction: 0.8115533396399963
  sensor_noise: 1.1543116367791117
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2847459715993349
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0789257906654762
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-4
  object:
    shape: cylinder
    mass: 0.4554991405398897
    friction: 1.2482498175395829
  sensor_noise: 1.7787837963948907
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.39208946544377854
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09205324382645069
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-5
  object:
    shape: cylinder
    mass: 0.22221666966076936
    friction: 0.6949690134652289
  sensor_noise: 0.8106930950128657
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.15609083661175302
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08822100360595408
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-6
  object:
    shape: cylinder
    mass: 0.12821415265799216
    friction: 0.9850486537043293
  sensor_noise: 1.3839900955087994
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.24656970082234572
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0357379985836552
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-7
  object:
    shape: cylinder
    mass: 0.4727889181446539
    friction: 0.8206104374449054
  sensor_noise: 1.8207141364467936
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.44035832223694515
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05356043207332378
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-8
  object:
    shape: cylinder
    mass: 0.2519852880160798
    friction: 1.408121598587556
  sensor_noise: 1.6159266981973168
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2843392203547609
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06468098908919809
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-9
  object:
    shape: cylinder
    mass: 0.05111038938325377
    friction: 1.119842618412012
  sensor_noise: 1.2856323963810945
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1725157520136938
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.02487142809180866
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-10
  object:
    shape: cylinder
    mass: 0.12600771900381774
    friction: 0.6752924903307962
  sensor_noise: 1.6977389728318228
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.19539547268751642
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05232557539300925
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-11
  object:
    shape: cylinder
    mass: 0.45073228932843795
    friction: 1.0177175530604803
  sensor_noise: 0.5450182054349739
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4136646899449685
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0796000266985544
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-12
  object:
    shape: cylinder
    mass: 0.2642828379968503
    friction: 1.4342476843615213
  sensor_noise: 1.5618845668163135
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.13362227970189056
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05673445050603061
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-13
  object:
    shape: cylinder
    mass: 0.41333781540272824
    friction: 1.1199127712847117
  sensor_noise: 0.600363478016236
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1291798714349477
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.025165499194231673
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-14
  object:
    shape: cylinder
    mass: 0.25055407434467547
    friction: 0.9438410111106046
  sensor_noise: 1.3983318515076988
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.34441395790155527
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08514113064563321
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-15
  object:
    shape: cylinder
    mass: 0.0644465764232405
    friction: 0.9429379031050976
  sensor_noise: 0.5688205855180729
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2097546312389328
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0599041856513856
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-16
  object:
    shape: cylinder
    mass: 0.34589827805276696
    friction: 1.3819972732744465
  sensor_noise: 0.5972202901187968
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.21989732505855886
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05136391833809581
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-17
  object:
    shape: cylinder
    mass: 0.09691834993432139
    friction: 1.1724131620501326
  sensor_noise: 1.1134481458643257
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4517329427535297
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03980082681215209
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-18
  object:
    shape: cylinder
    mass: 0.3988558826627002
    friction: 0.9438515906701561
  sensor_noise: 1.5898127750110376
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.29092304771133914
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.052363136470417626
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-19
  object:
    shape: cylinder
    mass: 0.37186541704713905
    friction: 1.3711612044392658
  sensor_noise: 0.573523452117227
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.12372969141758153
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04297871172521574
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-20
  object:
    shape: cylinder
    mass: 0.13128941101329117
    friction: 1.1511757363477484
  sensor_noise: 1.6542767714337896
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.36766714287835944
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08431173561798765
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-21
  object:
    shape: cylinder
    mass: 0.1384709557388093
    friction: 0.5170902607696405
  sensor_noise: 1.9773730159907155
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.17296090308721584
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03496706653897928
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-22
  object:
    shape: cylinder
    mass: 0.34709873542335823
    friction: 1.125375325488969
  sensor_noise: 1.6327637469820269
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.32245396408599747
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08881359933401296
  label: joint_grasp
  faults: []
- name: cylinder-joint_grasp-23
  object:
    shape: cylinder
    mass: 0.1671675761514696
    friction: 1.062891377685792
  sensor_noise: 1.5127664032293877
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.19247425927892658
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0855710675915003
  label: joint_grasp
  faults: []
- name: cylinder-twist-0
  object:
    shape: cylinder
    mass: 0.45766849983263486
    friction: 0.944719152415346
  sensor_noise: 1.227216566018649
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
    magnitude: 0.03250277411109109
    onset: 0.5
    duration: 1.4398160973138634
    rise: 0.5907375281176913
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-1
  object:
    shape: cylinder
    mass: 0.1520117094310394
    friction: 0.7583948183335245
  sensor_noise: 0.7699215828715487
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
    magnitude: 0.0348675629003046
    onset: 0.5
    duration: 1.4823356568270332
    rise: 0.4330660014926379
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-2
  object:
    shape: cylinder
    mass: 0.11891897691285033
    friction: 0.8889322738835719
  sensor_noise: 1.677315940438747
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
    magnitude: 0.020285841611578787
    onset: 0.5
    duration: 1.2015688729000886
    rise: 0.4310396323321706
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-3
  object:
    shape: cylinder
    mass: 0.42645272828948183
    friction: 1.2442096844446717
  sensor_noise: 0.6129874708410569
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
    magnitude: 0.015928873385543392
    onset: 0.5
    duration: 1.6191441984627648
    rise: 0.506881299216484
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-4
  object:
    shape: cylinder
    mass: 0.0967315379029288
    friction: 0.9319658746977512
  sensor_noise: 1.4848392812835127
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
    magnitude: 0.022507698508033656
    onset: 0.5
    duration: 1.074005639899521
    rise: 0.37118476142116796
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-5
  object:
    shape: cylinder
    mass: 0.16351668245519588
    friction: 1.349997708181021
  sensor_noise: 0.6985910042776121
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
    magnitude: 0.03077204857479738
    onset: 0.5
    duration: 1.693685714250485
    rise: 0.5257894439489625
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-6
  object:
    shape: cylinder
    mass: 0.06530716400505265
    friction: 1.0227588375819385
  sensor_noise: 1.2279457201621813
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
    magnitude: 0.03736744171871127
    onset: 0.5
    duration: 1.5461226266527364
    rise: 0.48656006351526787
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-7
  object:
    shape: cylinder
    mass: 0.47055534641442853
    friction: 0.8052470683878595
  sensor_noise: 1.4957212669166629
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
    magnitude: 0.015160912502085244
    onset: 0.5
    duration: 1.1199407389009752
    rise: 0.3213712394027378
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-8
  object:
    shape: cylinder
    mass: 0.11440300941549325
    friction: 0.8015886080709226
  sensor_noise: 1.5888203378653123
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
    magnitude: 0.025951417658022204
    onset: 0.5
    duration: 1.1128417207552275
    rise: 0.484963067166099
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-9
  object:
    shape: cylinder
    mass: 0.22599861754920503
    friction: 1.2768654505656962
  sensor_noise: 1.6640567850837433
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
    magnitude: 0.03161815248279531
    onset: 0.5
    duration: 1.0485470832880566
    rise: 0.20078226616937106
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-10
  object:
    shape: cylinder
    mass: 0.3777353061995324
    friction: 0.5526388772700533
  sensor_noise: 1.069085996399402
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
    magnitude: 0.014205555602090504
    onset: 0.5
    duration: 1.209861010988854
    rise: 0.21821238282645125
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-11
  object:
    shape: cylinder
    mass: 0.3465983872478652
    friction: 0.5419405950474065
  sensor_noise: 0.6563640655218901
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
    magnitude: 0.02498937828087818
    onset: 0.5
    duration: 1.503521990202521
    rise: 0.46873757437607527
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-12
  object:
    shape: cylinder
    mass: 0.2239641480545832
    friction: 1.3249298018065137
  sensor_noise: 1.2229835241469398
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
    magnitude: 0.023190993119462155
    onset: 0.5
    duration: 1.6155489056426606
    rise: 0.47405429611611744
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-13
  object:
    shape: cylinder
    mass: 0.2849104571947533
    friction: 1.1026750396751086
  sensor_noise: 1.180241069625565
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
    magnitude: 0.02550145724081647
    onset: 0.5
    duration: 1.4649040863432974
    rise: 0.48857533204936526
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-14
  object:
    shape: cylinder
    mass: 0.4350022560894544
    friction: 1.3165246795438383
  sensor_noise: 1.547369907578616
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
    magnitude: 0.023886924185034464
    onset: 0.5
    duration: 1.0896695300759331
    rise: 0.4013673139225844
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-15
  object:
    shape: cylinder
    mass: 0.2842991151327389
    friction: 0.5540854008424935
  sensor_noise: 1.6200629585231174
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
    magnitude: 0.012286821525403573
    onset: 0.5
    duration: 1.7589046389715604
    rise: 0.5896327378395799
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-16
  object:
    shape: cylinder
    mass: 0.29086935453612955
    friction: 1.2695642853599582
  sensor_noise: 1.4010690865910798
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
    magnitude: 0.028460855179548807
    onset: 0.5
    duration: 1.0836901925540054
    rise: 0.20169476791460653
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-17
  object:
    shape: cylinder
    mass: 0.1597004924084186
    friction: 1.3075268895797008
  sensor_noise: 0.613725413911405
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
    magnitude: 0.03929034062419502
    onset: 0.5
    duration: 1.054250535725661
    rise: 0.25692193423976895
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-18
  object:
    shape: cylinder
    mass: 0.13423133332423803
    friction: 1.4010641887151996
  sensor_noise: 1.834329222311269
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
    magnitude: 0.03779771560462738
    onset: 0.5
    duration: 1.1097428305926205
    rise: 0.3638645001454363
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-19
  object:
    shape: cylinder
    mass: 0.2158540017968526
    friction: 1.2683209591767572
  sensor_noise: 0.9600265625535582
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
    magnitude: 0.014425463398510077
    onset: 0.5
    duration: 1.43918875072992
    rise: 0.41182857032932824
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-20
  object:
    shape: cylinder
    mass: 0.47444205728899563
    friction: 1.3650422909346958
  sensor_noise: 1.8400098229462012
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
    magnitude: 0.0271541346845904
    onset: 0.5
    duration: 1.584231692381345
    rise: 0.4880425845746113
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-21
  object:
    shape: cylinder
    mass: 0.1982538249950978
    friction: 1.3561266058372798
  sensor_noise: 0.5390300426983485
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
    magnitude: 0.026393341756410428
    onset: 0.5
    duration: 1.2980955353266799
    rise: 0.24884415249298014
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-22
  object:
    shape: cylinder
    mass: 0.15246649537051182
    friction: 0.9371955911437136
  sensor_noise: 0.7225994052165008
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
    magnitude: 0.02069562393195409
    onset: 0.5
    duration: 1.3342478600681453
    rise: 0.23364366202357703
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-twist-23
  object:
    shape: cylinder
    mass: 0.0668292448447887
    friction: 0.6546793563893558
  sensor_noise: 1.8324573655044496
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
    magnitude: 0.03937288949743669
    onset: 0.5
    duration: 1.5143195006106578
    rise: 0.4638966874227837
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: cylinder-bump-0
  object:
    shape: cylinder
    mass: 0.31136585059119576
    friction: 0.985753785393378
  sensor_noise: 1.5031112525445394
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
    magnitude: 3.248538365942774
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
    mass: 0.13533365460442154
    friction: 1.2620628182550533
  sensor_noise: 1.1904736814598242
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
    magnitude: 4.296785413208311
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
    mass: 0.35381153637042717
    friction: 1.2479050226474775
  sensor_noise: 0.8282499519006861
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
    magnitude: 4.265693390345218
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
    mass: 0.1599254551059391
    friction: 0.5868334177457284
  sensor_noise: 0.7040775570534301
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
    magnitude: 5.756869150494754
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
    mass: 0.26867806983594816
    friction: 0.5971885172687211
  sensor_noise: 1.5780161072406693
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
    magnitude: 3.007967035593954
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
    mass: 0.24788649452801792
    friction: 0.8448980720847684
  sensor_noise: 0.8914738310934928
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
    magnitude: 8.466956985309732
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
    mass: 0.2900246741318861
    friction: 0.7668095580130969
  sensor_noise: 1.52885636862053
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
    magnitude: 7.431771833252311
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
    mass: 0.48328197956330626
    friction: 1.286384423277687
  sensor_noise: 1.7205637388423203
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
    magnitude: 3.436898888890887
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
    mass: 0.08911677270188924
    friction: 1.2227031205270569
  sensor_noise: 0.7873848131512382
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
    magnitude: 3.0477708117078373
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
    mass: 0.16555441564439238
    friction: 1.2944451068240657
  sensor_noise: 1.3657384028848503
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
    magnitude: 8.296977201999692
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
    mass: 0.10923687613523704
    friction: 1.149476110971043
  sensor_noise: 1.4222429484619474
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
    magnitude: 4.916381089385046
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
    mass: 0.21478126012413012
    friction: 0.7851986174499138
  sensor_noise: 1.8236417891360173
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
    magnitude: 9.03492317897936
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
    mass: 0.3667034047067456
    friction: 0.5146506415816483
  sensor_noise: 0.5150267074802937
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
    magnitude: 6.323281092146754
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
    mass: 0.2166313569840912
    friction: 1.1964845571713052
  sensor_noise: 1.623364736399624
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
    magnitude: 9.165676140958112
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
    mass: 0.4970200935805123
    friction: 0.994077491626266
  sensor_noise: 1.0962788348041717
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
    magnitude: 3.1055498158967065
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
    mass: 0.3543192759913553
    friction: 0.9810908774359074
  sensor_noise: 1.1583356085725287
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
    magnitude: 6.049059574585547
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-16
  object:
    shape: cylinder
    mass: 0.07462638201875435
    friction: 1.1470113547374154
  sensor_noise: 0.5247199191526709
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
    magnitude: 9.408656998050974
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-17
  object:
    shape: cylinder
    mass: 0.05886312102534616
    friction: 1.4135343168815546
  sensor_noise: 0.9549237000948114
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
    magnitude: 4.871720278627775
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-18
  object:
    shape: cylinder
    mass: 0.1948232575074928
    friction: 0.8109649798820633
  sensor_noise: 1.7166134116241865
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
    magnitude: 3.3628277738024206
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-19
  object:
    shape: cylinder
    mass: 0.47571985532447825
    friction: 1.4610570215483212
  sensor_noise: 1.8545489144901368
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
    magnitude: 4.37956425941718
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-20
  object:
    shape: cylinder
    mass: 0.4518779198016957
    friction: 0.9463270317099166
  sensor_noise: 1.8794687106556656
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
    magnitude: 3.3868176299542876
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-21
  object:
    shape: cylinder
    mass: 0.30718458156092854
    friction: 1.098076178070785
  sensor_noise: 0.8921969894443524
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
    magnitude: 6.515368525616145
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-22
  object:
    shape: cylinder
    mass: 0.05713109766916166
    friction: 0.5707620167390275
  sensor_noise: 1.9723443235128946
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
    magnitude: 5.272691554445215
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: cylinder-bump-23
  object:
    shape: cylinder
    mass: 0.2940495071186775
    friction: 0.9124033460069696
  sensor_noise: 1.547132128866828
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
    magnitude: 9.667058309024991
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
    mass: 0.17882972947783005
    friction: 0.9403534257300965
  sensor_noise: 1.2252552172342008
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
    magnitude: 6.546731955192923
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 9.210682709542056
    tremor: 0.02693563789591594
    rate: 5.33790630915272
  label: back
  faults: []
- name: cylinder-insist-1
  object:
    shape: cylinder
    mass: 0.45060586853338663
    friction: 1.302055933005768
  sensor_noise: 0.99586511628086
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
    magnitude: 5.886446500046063
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 8.769838792352235
    tremor: 0.060739190701275744
    rate: 3.1769689339582525
  label: back
  faults: []
- name: cylinder-insist-2
  object:
    shape: cylinder
    mass: 0.2511924682004859
    friction: 0.7491485506527383
  sensor_noise: 0.638990004256993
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
    magnitude: 7.88659236166649
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 5.589898485582145
    tremor: 0.042532822326146004
    rate: 7.77334757823219
  label: back
  faults: []
- name: cylinder-insist-3
  object:
    shape: cylinder
    mass: 0.4678252427757942
    friction: 1.415503254845445
  sensor_noise: 0.547491158809952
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
    magnitude: 4.342373431929989
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 13.196375063901254
    tremor: 0.021393516396980335
    rate: 3.82166672907114
  label: back
  faults: []
- name: cylinder-insist-4
  object:
    shape: cylinder
    mass: 0.49588539966704676
    friction: 1.2248322254984139
  sensor_noise: 1.0401181795069283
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
    magnitude: 7.633823358892217
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 6.878692948693073
    tremor: 0.052897616619405396
    rate: 6.774381291997757
  label: back
  faults: []
- name: cylinder-insist-5
  object:
    shape: cylinder
    mass: 0.3072587766008251
    friction: 0.9864439147743967
  sensor_noise: 0.5289584011244596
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
    magnitude: 6.117878845155984
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.957431716393149
    tremor: 0.07394625512902371
    rate: 7.155271507430843
  label: back
  faults: []
- name: cylinder-insist-6
  object:
    shape: cylinder
    mass: 0.3846765658187267
    friction: 1.2724058053997507
  sensor_noise: 0.5223222802961802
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
    magnitude: 5.11434431494868
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 14.621132904196259
    tremor: 0.05976681205190273
    rate: 4.1953244800297576
  label: back
  faults: []
- name: cylinder-insist-7
  object:
    shape: cylinder
    mass: 0.4417367050209132
    friction: 0.864399802432457
  sensor_noise: 1.5321824232088173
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
    magnitude: 7.089658741307162
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.095726454661944
    tremor: 0.06143281917317773
    rate: 8.580008331707742
  label: back
  faults: []
- name: cylinder-insist-8
  object:
    shape: cylinder
    mass: 0.10432204369602127
    friction: 1.0690867534708999
  sensor_noise: 1.58450503201872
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
    magnitude: 4.620983450966246
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 9.97434474382344
    tremor: 0.00527655633576968
    rate: 4.7920830405944415
  label: back
  faults: []
- name: cylinder-insist-9
  object:
    shape: cylinder
    mass: 0.39229887299647637
    friction: 0.6671157186167337
  sensor_noise: 1.6336398349489543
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
    magnitude: 5.4874524378019185
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.888602474384301
    tremor: 0.052357527408541826
    rate: 7.542565231953957
  label: back
  faults: []
- name: cylinder-insist-10
  object:
    shape: cylinder
    mass: 0.27548778297626225
    friction: 0.9103715603773955
  sensor_noise: 1.2908285132718142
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
    magnitude: 7.080151507610667
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 16.941945725343608
    tremor: 0.029851951905327124
    rate: 5.513006675239266
  label: back
  faults: []
- name: cylinder-insist-11
  object:
    shape: cylinder
    mass: 0.45257958507408624
    friction: 1.066830324282738
  sensor_noise: 1.8287357586683375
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
    magnitude: 4.26561571026782
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 18.132278537157983
    tremor: 0.06867698279950721
    rate: 3.623890962607267
  label: back
  faults: []
- name: cylinder-insist-12
  object:
    shape: cylinder
    mass: 0.2715176221376422
    friction: 1.2817473292734407
  sensor_noise: 1.2567616350920323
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
    magnitude: 5.8111726001962545
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 11.944188638293925
    tremor: 0.02560820211847907
    rate: 3.2967072485115265
  label: back
  faults: []
- name: cylinder-insist-13
  object:
    shape: cylinder
    mass: 0.42562804987350605
    friction: 0.7686064359299235
  sensor_noise: 0.5822961241747688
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
    magnitude: 7.881143454063748
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 15.882955547705537
    tremor: 0.05742172031241289
    rate: 9.20963450893431
  label: back
  faults: []
- name: cylinder-insist-14
  object:
    shape: cylinder
    mass: 0.34675009632340775
    friction: 0.7589665319262382
  sensor_noise: 1.8587206676922967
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
    magnitude: 4.81402904448378
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 2.25856236404125
    tremor: 0.047685455974540124
    rate: 6.7143102684170755
  label: back
  faults: []
- name: cylinder-insist-15
  object:
    shape: cylinder
    mass: 0.07141462226007422
    friction: 0.8358229743419758
  sensor_noise: 0.8901244078797561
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
    magnitude: 7.982152135169346
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 19.801149749375703
    tremor: 0.04466127977531627
    rate: 6.903221034462485
  label: back
  faults: []
- name: cylinder-insist-16
  object:
    shape: cylinder
    mass: 0.19579039157027933
    friction: 1.239315965628447
  sensor_noise: 0.9989897420870789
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
    magnitude: 6.1688417891597895
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 5.969952110458852
    tremor: 0.04168302823333961
    rate: 9.427967698526631
  label: back
  faults: []
- name: cylinder-insist-17
  object:
    shape: cylinder
    mass: 0.45705531057788956
    friction: 1.118946157204035
  sensor_noise: 1.6476854246600297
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
    magnitude: 6.341264382932897
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 18.52711145478826
    tremor: 0.06105524775079058
    rate: 6.900396514103037
  label: back
  faults: []
- name: cylinder-insist-18
  object:
    shape: cylinder
    mass: 0.1890615730449281
    friction: 1.4346871770751595
  sensor_noise: 1.3735116006028076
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
    magnitude: 7.012791783801755
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.753191569471372
    tremor: 0.029320352887700275
    rate: 6.374809354752366
  label: back
  faults: []
- name: cylinder-insist-19
  object:
    shape: cylinder
    mass: 0.48748588538120124
    friction: 0.850039685394674
  sensor_noise: 1.5939910836418107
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
    magnitude: 7.542998570206192
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 18.08871092265833
    tremor: 0.014457785362315735
    rate: 7.707559111633208
  label: back
  faults: []
- name: cylinder-insist-20
  object:
    shape: cylinder
    mass: 0.272026239551639
    friction: 1.4914388505566611
  sensor_noise: 1.037743007644922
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
    magnitude: 7.093823479192412
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 10.523031950189734
    tremor: 0.07309023270687584
    rate: 9.865084670823013
  label: back
  faults: []
- name: cylinder-insist-21
  object:
    shape: cylinder
    mass: 0.3874433209214933
    friction: 0.503436422654485
  sensor_noise: 1.953325461699767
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
    magnitude: 7.362852361663143
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 19.752468528486343
    tremor: 0.018498295880807227
    rate: 8.08805962350121
  label: back
  faults: []
- name: cylinder-insist-22
  object:
    shape: cylinder
    mass: 0.34785586835265747
    friction: 1.1557190939912645
  sensor_noise: 1.5597792904356682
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
    magnitude: 4.076022864782921
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 18.872983714301643
    tremor: 0.04865116092658942
    rate: 8.269947262105475
  label: back
  faults: []
- name: cylinder-insist-23
  object:
    shape: cylinder
    mass: 0.3881521355506552
    friction: 1.1033575271849125
  sensor_noise: 1.033986291316076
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
    magnitude: 4.99683871446587
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 3.590548788153729
    tremor: 0.0778906704102986
    rate: 8.391326615142189
  label: back
  faults: []
- name: cylinder-approach-0
  object:
    shape: cylinder
    mass: 0.13302838018101534
    friction: 1.0383272797418388
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9405685225614522
    displacement:
    - -0.31692294310374886
    - 0.23046764787795362
    - 0.09351554215237076
    turn_deg:
    - 13.472422265494243
    - 22.15138365008378
    - 80.857856190235
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.28197298571229
    onset: 2.072982537508073
    duration: 1.658087321510052
    rise: 0.518858054023492
    off_axis_deg: 7.4147918445711465
    tremor: 0.00139740232681123
  label: approach
  faults: []
- name: cylinder-approach-1
  object:
    shape: cylinder
    mass: 0.49126936169772045
    friction: 0.8325925963343902
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.387054515345898
    displacement:
    - -0.25131049486321294
    - 0.5016960659207742
    - 0.2079218832215451
    turn_deg:
    - 22.269568388737763
    - -2.9379903683538924
    - -48.90663647838593
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.2933572938027864
    onset: 2.6160420035119016
    duration: 1.8744213913522065
    rise: 0.5757729755401853
    off_axis_deg: 19.104490361139863
    tremor: 0.058835746946160825
  label: approach
  faults: []
- name: cylinder-approach-2
  object:
    shape: cylinder
    mass: 0.25393503220166824
    friction: 1.0076840419642348
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9754626559562803
    displacement:
    - 0.06956256161073808
    - 0.32864585959327686
    - -0.12199206280427582
    turn_deg:
    - 5.856424484616506
    - 11.352172956721136
    - 17.07383753208542
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.913058790706724
    onset: 2.126906222217106
    duration: 1.6407815053968102
    rise: 0.2814132299332323
    off_axis_deg: 19.287677926911055
    tremor: 0.07894863013542493
  label: approach
  faults: []
- name: cylinder-approach-3
  object:
    shape: cylinder
    mass: 0.2777409816119759
    friction: 0.6172887310931877
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8095801080301629
    displacement:
    - 0.22460724163397816
    - 0.05169765403530832
    - 0.060013796027509884
    turn_deg:
    - -0.3435586523968569
    - -0.538726412933725
    - -73.17925265872911
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.7349569659991673
    duration: 2.116513160522377
    rise: 0.757020439847955
    off_axis_deg: 4.624190015389407
    tremor: 0.04481508632293776
  label: approach
  faults: []
- name: cylinder-approach-4
  object:
    shape: cylinder
    mass: 0.12963000653110057
    friction: 1.1743776984115835
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.018688164708597
    displacement:
    - -0.07211831479722199
    - 0.37976122553673614
    - 0.18578306615083529
    turn_deg:
    - 1.979448908226502
    - -5.411004356541692
    - 23.264928672725006
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.453014397153155
    onset: 1.5257254011870862
    duration: 1.4433022622345788
    rise: 0.2367619363954205
    off_axis_deg: 0.04697087942060252
    tremor: 0.022082847604741645
  label: approach
  faults: []
- name: cylinder-approach-5
  object:
    shape: cylinder
    mass: 0.2664010620005421
    friction: 0.5840516904409212
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.6322012256273143
    displacement:
    - 0.0693438111064116
    - -0.03793090900170607
    - 0.21216043157073672
    turn_deg:
    - 2.5186042322702114
    - 6.404892640092933
    - 62.421755088767185
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.8358725084963936
    duration: 1.5367748918789956
    rise: 0.6339124676769268
    off_axis_deg: 3.2369272389679926
    tremor: 0.040626232966919924
  label: approach
  faults: []
- name: cylinder-approach-6
  object:
    shape: cylinder
    mass: 0.30479086488160206
    friction: 1.1908595102417194
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7760381067831281
    displacement:
    - 0.23263579395340897
    - -0.16338034104021573
    - -0.043237266879874066
    turn_deg:
    - 6.92156217935608
    - 0.5297606584780701
    - 30.19811188853477
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.147624415868319
    onset: 1.6177605895187492
    duration: 1.3508370817115107
    rise: 0.4421706189366868
    off_axis_deg: 12.334846022566513
    tremor: 0.0151417977165048
  label: approach
  faults: []
- name: cylinder-approach-7
  object:
    shape: cylinder
    mass: 0.10442737908757918
    friction: 1.1037157876673547
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8539514001437027
    displacement:
    - -0.04466800913859481
    - -0.14120927579591375
    - -0.17115771862523865
    turn_deg:
    - 11.88484105708146
    - 1.6228400739778626
    - 71.2830314100541
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.935696445402539
    onset: 2.25543501485118
    duration: 1.97670053564863
    rise: 0.6786640753207411
    off_axis_deg: 19.25353763089461
    tremor: 0.03269145673857295
  label: approach
  faults: []
- name: cylinder-approach-8
  object:
    shape: cylinder
    mass: 0.13316272016963773
    friction: 1.4610560017481302
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.866188554391473
    displacement:
    - -0.13470831458719226
    - 0.3044406320449166
    - -0.11419153307071425
    turn_deg:
    - -1.46713966327987
    - -6.16427749725671
    - 75.20110803173648
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.1076308410800073
    onset: 1.486818946822365
    duration: 1.5198949188518942
    rise: 0.2662792496371594
    off_axis_deg: 8.615022651953755
    tremor: 0.020029067061294672
  label: approach
  faults: []
- name: cylinder-approach-9
  object:
    shape: cylinder
    mass: 0.49302752576262787
    friction: 1.1941628915368927
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.065795269300216
    displacement:
    - 0.27052038800433176
    - 0.48030080373988926
    - -0.1918164693875498
    turn_deg:
    - 14.69048363105334
    - -9.482517709321284
    - -56.77750017336566
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.780912678008538
    onset: 2.4508652336035266
    duration: 1.7720966367058384
    rise: 0.6974963899493767
    off_axis_deg: 2.225314170505701
    tremor: 0.078326396699265
  label: approach
  faults: []
- name: cylinder-approach-10
  object:
    shape: cylinder
    mass: 0.4926039315963169
    friction: 0.8261596763049447
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0780531233361175
    displacement:
    - 0.08130579381103606
    - 0.4034418380947879
    - -0.1627602947071284
    turn_deg:
    - -12.785679105771733
    - 23.12944890821481
    - -19.910581174090197
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.0085776042329546
    onset: 2.240082338077187
    duration: 1.4154504757184116
    rise: 0.2942079473613083
    off_axis_deg: 11.63364031159887
    tremor: 0.027938331345893345
  label: approach
  faults: []
- name: cylinder-approach-11
  object:
    shape: cylinder
    mass: 0.12324372425156759
    friction: 1.0696443760408103
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2599502318125941
    displacement:
    - 0.05375973360316528
    - 0.35117533896306813
    - -0.4174819350250803
    turn_deg:
    - 10.19089646053059
    - 6.201914747682223
    - -39.41997970579939
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.560435635816569
    onset: 2.256611747725044
    duration: 1.702549408591039
    rise: 0.4351543674307293
    off_axis_deg: 18.935812773788104
    tremor: 0.06566588005855373
  label: approach
  faults: []
- name: cylinder-approach-12
  object:
    shape: cylinder
    mass: 0.1942430686262404
    friction: 0.8971265336210293
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2926265294658263
    displacement:
    - -0.43733632130556216
    - 0.3461444890402311
    - -0.15466800219804164
    turn_deg:
    - 11.846813014771973
    - -9.145188025633447
    - 16.823512531689502
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.5594812951571155
    duration: 1.4688466573248111
    rise: 0.4657568067060436
    off_axis_deg: 3.227638764256784
    tremor: 0.05046949648805165
  label: approach
  faults: []
- name: cylinder-approach-13
  object:
    shape: cylinder
    mass: 0.059478063309714016
    friction: 0.8886077884609991
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0904368847392873
    displacement:
    - 0.39524501427619435
    - 0.14165602720275855
    - 0.017642504637449496
    turn_deg:
    - -3.2427291377441585
    - -3.72702931899013
    - 43.91200859410898
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.2942971285265608
    onset: 2.4791462248259526
    duration: 1.5384332189381482
    rise: 0.4561049799404266
    off_axis_deg: 12.378588706223233
    tremor: 0.01003297583615244
  label: approach
  faults: []
- name: cylinder-approach-14
  object:
    shape: cylinder
    mass: 0.18956602292118502
    friction: 0.6275141573523594
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.6926309527960473
    displacement:
    - -0.19183805279425947
    - 0.1565539308568653
    - 0.0007810011376545531
    turn_deg:
    - 8.040631150274843
    - 6.521984414090028
    - -19.755479314970316
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.085957824892722
    onset: 1.568346666304003
    duration: 1.918273434014311
    rise: 0.7246293399616992
    off_axis_deg: 5.392583953052455
    tremor: 0.07081844578553119
  label: approach
  faults: []
- name: cylinder-approach-15
  object:
    shape: cylinder
    mass: 0.41534327602120713
    friction: 0.5158308442010046
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0979323614072987
    displacement:
    - 0.3242417295057744
    - -0.3268701870459992
    - -0.07205945582514311
    turn_deg:
    - 5.409673929899308
    - 1.8676848422289667
    - -7.605380702824206
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.8641800124986605
    onset: 2.1885179449508927
    duration: 1.2591417390592219
    rise: 0.40766060340404386
    off_axis_deg: 14.085432226446724
    tremor: 0.05271484788687515
  label: approach
  faults: []
- name: cylinder-approach-16
  object:
    shape: cylinder
    mass: 0.20991218832139474
    friction: 0.9332644340374968
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9645576732742642
    displacement:
    - 0.12223627481359943
    - 0.2593079344925916
    - 0.16561806937867174
    turn_deg:
    - -12.924530644691533
    - 5.047737410739821
    - 63.77897683501794
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.580655307026503
    onset: 1.9145336046494517
    duration: 1.4531218828021215
    rise: 0.3479719304218431
    off_axis_deg: 15.462800423884318
    tremor: 0.01860563235025311
  label: approach
  faults: []
- name: cylinder-approach-17
  object:
    shape: cylinder
    mass: 0.36182370747662895
    friction: 0.8129534092344584
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7974436865285179
    displacement:
    - -0.13459857161448258
    - 0.1596586789174683
    - 0.21097764383439854
    turn_deg:
    - -8.536349363698967
    - 0.45490604374010063
    - 75.08966525093203
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.0366852855948308
    duration: 1.7111641626638618
    rise: 0.21822137529440044
    off_axis_deg: 16.405678520737336
    tremor: 0.04494175798024151
  label: approach
  faults: []
- name: cylinder-approach-18
  object:
    shape: cylinder
    mass: 0.30789943471135917
    friction: 0.8743839363695006
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0449093453881504
    displacement:
    - -0.001999723770213209
    - 0.15426462022335133
    - 0.5575927811016427
    turn_deg:
    - 5.984038986986337
    - -20.151280775282054
    - 46.632930122164595
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.2260160419315644
    duration: 1.8703872534235768
    rise: 0.5772934213690745
    off_axis_deg: 0.7863477919441686
    tremor: 0.056624959150903875
  label: approach
  faults: []
- name: cylinder-approach-19
  object:
    shape: cylinder
    mass: 0.12907586320800868
    friction: 0.5649954851329174
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8716191375207348
    displacement:
    - -0.2015726348909455
    - -0.03291903556936148
    - 0.211057591685732
    turn_deg:
    - 2.2255641008915124
    - 0.4211498989318609
    - 31.932660817206553
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.342711448601433
    duration: 1.9276122142068908
    rise: 0.666217030896705
    off_axis_deg: 12.513022460427809
    tremor: 0.06276741985103215
  label: approach
  faults: []
- name: cylinder-approach-20
  object:
    shape: cylinder
    mass: 0.3650852979760008
    friction: 1.4459012891755094
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1687983194996452
    displacement:
    - 0.09261483141624975
    - 0.448553241074128
    - 0.25016094677360956
    turn_deg:
    - 6.096186371722166
    - -22.40232630271987
    - 30.66751590027978
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.4513008274567696
    onset: 1.9483761771156154
    duration: 1.679499155216233
    rise: 0.251996269768903
    off_axis_deg: 18.28427262030592
    tremor: 0.0767477148890085
  label: approach
  faults: []
- name: cylinder-approach-21
  object:
    shape: cylinder
    mass: 0.07337354833914604
    friction: 1.057812094482351
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8226976332057548
    displacement:
    - -0.03112420548814176
    - -0.1133411185170086
    - -0.32096670084939866
    turn_deg:
    - -10.758556864543486
    - 12.704310687931896
    - 86.42568604834238
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.16431362440182
    onset: 1.3244570802455882
    duration: 1.460135211800394
    rise: 0.31536686420489946
    off_axis_deg: 12.431894570212744
    tremor: 0.012153141004633144
  label: approach
  faults: []
- name: cylinder-approach-22
  object:
    shape: cylinder
    mass: 0.2643990144583342
    friction: 1.4480683450558356
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7086379631084483
    displacement:
    - 0.09262171690907554
    - 0.21609124411433892
    - -0.020089437612666756
    turn_deg:
    - -0.5195547951642039
    - -0.562568256732489
    - 49.60638187984796
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.0765683429918473
    duration: 1.33397748382989
    rise: 0.2908014525386112
    off_axis_deg: 19.451524141940048
    tremor: 0.05246518327976515
  label: approach
  faults: []
- name: cylinder-approach-23
  object:
    shape: cylinder
    mass: 0.22752996663122116
    friction: 1.2853266073962804
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.220665660696362
    displacement:
    - -0.23204649321996168
    - -0.39164337087851275
    - 0.20662122545604952
    turn_deg:
    - 21.725723330934773
    - 20.599908062043802
    - 76.66992391775068
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.2036881669914425
    onset: 2.1007352016271437
    duration: 1.7820384380567178
    rise: 0.5837650305289452
    off_axis_deg: 19.668315896989053
    tremor: 0.020875315501965145
  label: approach
  faults: []
- name: cylinder-sequence-front-up
  object:
    shape: cylinder
    mass: 0.3568731951588241
    friction: 0.847112776162674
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
    magnitude: 1.7978038852327263
    onset: 0.5
    duration: 1.5347958250028593
    rise: 0.5366092550433161
    off_axis_deg: 12.94484959666285
    tremor: 0.042331461439979505
  - kind: pull
    direction: up
    magnitude: 2.324625699683936
    onset: 2.8347958250028595
    duration: 1.6097783164060573
    rise: 0.4205286862943634
    off_axis_deg: 6.6916136714921715
    tremor: 0.037355588299058606
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.244574141408917
    duration: 2.02766680606961
    rise: 0.6132121444833065
    off_axis_deg: 1.5624475186969344
    tremor: 0.03275839941292557
  label: sequence
  faults: []
- name: cylinder-sequence-front-down
  object:
    shape: cylinder
    mass: 0.39642914810469354
    friction: 0.6575526413105703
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
    magnitude: 3.4896365972542314
    onset: 0.5
    duration: 1.9200666017707948
    rise: 0.7053345000951545
    off_axis_deg: 16.44362897217917
    tremor: 0.06430058162166537
  - kind: pull
    direction: down
    magnitude: 4.9971711400556735
    onset: 3.220066601770795
    duration: 1.5911915720276413
    rise: 0.7233027360368849
    off_axis_deg: 9.553362176940114
    tremor: 0.0705889327162997
  - kind: pull
    direction: back
    magnitude: 2.818930544092305
    onset: 5.611258173798436
    duration: 1.5871417180818685
    rise: 0.6810938886700151
    off_axis_deg: 10.869804142208036
    tremor: 0.035950137289405104
  label: sequence
  faults: []
- name: cylinder-sequence-front-twist
  object:
    shape: cylinder
    mass: 0.3369390316526027
    friction: 0.8894714435435332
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
    magnitude: 3.445908072008865
    onset: 0.5
    duration: 1.5902278858449628
    rise: 0.3678416898791824
    off_axis_deg: 14.262855624189932
    tremor: 0.017115558015544926
  - kind: torque
    axis: pitch
    magnitude: 0.010121548237121521
    onset: 2.890227885844963
    duration: 1.3265916846865902
    rise: 0.4943149116581972
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.290804663924619
    onset: 5.0168195705315535
    duration: 2.09424002988089
    rise: 0.7977313453336559
    off_axis_deg: 17.120422005625922
    tremor: 0.01542835257874863
  label: sequence
  faults: []
- name: cylinder-sequence-front-bump
  object:
    shape: cylinder
    mass: 0.1974084184588425
    friction: 0.6146245594124156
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
    magnitude: 1.7058385840085863
    onset: 0.5
    duration: 1.1549159250882317
    rise: 0.29543049552164796
    off_axis_deg: 15.524370004781671
    tremor: 0.07230271023352451
  - kind: impulse
    direction: back
    magnitude: 5.5933234262654
    onset: 2.4549159250882315
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.9237894677479312
    onset: 3.274915925088232
    duration: 1.4272977727134781
    rise: 0.4541994750564909
    off_axis_deg: 11.812508134257595
    tremor: 0.021432672449401623
  label: sequence
  faults: []
- name: cylinder-sequence-up-front
  object:
    shape: cylinder
    mass: 0.1659759712360838
    friction: 0.5586366258555647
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
    magnitude: 3.419387587773381
    onset: 0.5
    duration: 1.7118213491818106
    rise: 0.7844167469621739
    off_axis_deg: 9.57130711367414
    tremor: 0.05436248438548765
  - kind: pull
    direction: front
    magnitude: 3.649474325380472
    onset: 3.011821349181811
    duration: 1.6483870612095026
    rise: 0.38858961039872364
    off_axis_deg: 8.607469351168255
    tremor: 0.017941086799727418
  - kind: pull
    direction: back
    magnitude: 2.8351958573750555
    onset: 5.4602084103913135
    duration: 1.9950819482945845
    rise: 0.5532117324380575
    off_axis_deg: 4.751173658718981
    tremor: 0.0738817231370242
  label: sequence
  faults: []
- name: cylinder-sequence-up-down
  object:
    shape: cylinder
    mass: 0.35678996102453564
    friction: 1.1998485333067461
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
    magnitude: 1.764260107221161
    onset: 0.5
    duration: 1.5329002898955828
    rise: 0.6980943648214207
    off_axis_deg: 13.785894227990909
    tremor: 0.011799230865261245
  - kind: pull
    direction: down
    magnitude: 4.621978129458171
    onset: 2.8329002898955826
    duration: 1.734096230404293
    rise: 0.5202187115165643
    off_axis_deg: 8.751194069020352
    tremor: 0.021871195703486643
  - kind: pull
    direction: back
    magnitude: 2.948929465540834
    onset: 5.3669965202998755
    duration: 1.7121986632431976
    rise: 0.49160624968071565
    off_axis_deg: 17.0435600049713
    tremor: 0.015729650394627547
  label: sequence
  faults: []
- name: cylinder-sequence-up-twist
  object:
    shape: cylinder
    mass: 0.21294277603343442
    friction: 1.2069315172346133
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
    magnitude: 1.505543974275195
    onset: 0.5
    duration: 1.6116179936916621
    rise: 0.42357938441300924
    off_axis_deg: 2.17086200662975
    tremor: 0.07765236918775194
  - kind: torque
    axis: pitch
    magnitude: 0.03955748031600379
    onset: 2.911617993691662
    duration: 1.125949491836407
    rise: 0.4253675451998984
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0248974468857623
    onset: 4.837567485528068
    duration: 1.6953240556367932
    rise: 0.2027886164379411
    off_axis_deg: 0.6958880513526511
    tremor: 0.061545989979842904
  label: sequence
  faults: []
- name: cylinder-sequence-up-bump
  object:
    shape: cylinder
    mass: 0.47502232786592447
    friction: 0.7394793666208573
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
    magnitude: 1.4297466602833055
    onset: 0.5
    duration: 1.8022059169439175
    rise: 0.4632772234636361
    off_axis_deg: 8.210706431377988
    tremor: 0.0715712674040485
  - kind: impulse
    direction: front
    magnitude: 3.162856757255692
    onset: 3.102205916943918
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.000725587523425
    onset: 3.922205916943918
    duration: 1.5300548354642536
    rise: 0.31542180770982714
    off_axis_deg: 11.066796482839711
    tremor: 0.07883045195185799
  label: sequence
  faults: []
- name: cylinder-sequence-down-front
  object:
    shape: cylinder
    mass: 0.37137744965095615
    friction: 0.6387463435353982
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
    magnitude: 3.519457221501333
    onset: 0.5
    duration: 1.2845857045431468
    rise: 0.27413577275043105
    off_axis_deg: 10.000293302403186
    tremor: 0.04451282334363251
  - kind: pull
    direction: front
    magnitude: 1.5527339792558426
    onset: 2.584585704543147
    duration: 1.470083241606896
    rise: 0.5722608608929779
    off_axis_deg: 16.55963082563718
    tremor: 0.013073843952317912
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.854668946150043
    duration: 1.643115772278784
    rise: 0.4803033213019331
    off_axis_deg: 10.209226571029033
    tremor: 0.04116202913912103
  label: sequence
  faults: []
- name: cylinder-sequence-down-up
  object:
    shape: cylinder
    mass: 0.45544627347846456
    friction: 1.1628763528623247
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
    magnitude: 4.144746563676454
    onset: 0.5
    duration: 1.5931186083577726
    rise: 0.2795612048219898
    off_axis_deg: 7.963458973385274
    tremor: 0.025632484443650797
  - kind: pull
    direction: up
    magnitude: 2.4849768464746282
    onset: 2.8931186083577725
    duration: 1.9063573691907665
    rise: 0.5465374526031486
    off_axis_deg: 1.5037481379932616
    tremor: 0.030698686890959347
  - kind: pull
    direction: back
    magnitude: 2.1603078795623976
    onset: 5.599475977548539
    duration: 2.0082904088856695
    rise: 0.7119974803045912
    off_axis_deg: 17.42068508246775
    tremor: 0.005693599226677852
  label: sequence
  faults: []
- name: cylinder-sequence-down-twist
  object:
    shape: cylinder
    mass: 0.12195903756080247
    friction: 1.3405327003024108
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
    magnitude: 3.854702715337307
    onset: 0.5
    duration: 1.4752306788479586
    rise: 0.4632079229973717
    off_axis_deg: 15.437848736793205
    tremor: 0.07880434216838209
  - kind: torque
    axis: -yaw
    magnitude: 0.012792228320186297
    onset: 2.775230678847959
    duration: 1.344361650836447
    rise: 0.20341335385664505
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.9787272206002635
    onset: 4.919592329684406
    duration: 1.4758958942266238
    rise: 0.6403388905355529
    off_axis_deg: 11.874001436456926
    tremor: 0.0012104406604180262
  label: sequence
  faults: []
- name: cylinder-sequence-down-bump
  object:
    shape: cylinder
    mass: 0.3798362927251862
    friction: 1.0582273534060187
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
    magnitude: 4.2009374049105155
    onset: 0.5
    duration: 2.0245932363329935
    rise: 0.798275191861078
    off_axis_deg: 4.137591929804653
    tremor: 0.019799502094544383
  - kind: impulse
    direction: right
    magnitude: 5.739390130342188
    onset: 3.3245932363329933
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.144593236332994
    duration: 1.5888293424450954
    rise: 0.21394931327716493
    off_axis_deg: 14.5697177647654
    tremor: 0.058871954992432196
  label: sequence
  faults: []
- name: cylinder-sequence-twist-front
  object:
    shape: cylinder
    mass: 0.2564119049861077
    friction: 1.4032218686422007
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
    magnitude: 0.02078108150138952
    onset: 0.5
    duration: 1.1980601314323263
    rise: 0.517702210213096
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 1.371510985221228
    onset: 2.498060131432326
    duration: 1.7708587711971973
    rise: 0.27518288320828826
    off_axis_deg: 19.091794114434727
    tremor: 0.03456444962595353
  - kind: pull
    direction: back
    magnitude: 2.065160577108024
    onset: 5.068918902629523
    duration: 1.7178020282010404
    rise: 0.32530997443646154
    off_axis_deg: 15.003662530082515
    tremor: 0.04701037932051194
  label: sequence
  faults: []
- name: cylinder-sequence-twist-up
  object:
    shape: cylinder
    mass: 0.14807270197671352
    friction: 1.257858827673724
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
    magnitude: 0.031764320283827065
    onset: 0.5
    duration: 0.9160369593537776
    rise: 0.23738852955652004
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 4.437589613249083
    onset: 2.2160369593537776
    duration: 2.188923295572989
    rise: 0.7039446940292202
    off_axis_deg: 8.408823206058864
    tremor: 0.01735283340996774
  - kind: pull
    direction: back
    magnitude: 4.985642008678251
    onset: 5.204960254926767
    duration: 1.5859807333447367
    rise: 0.7443161809930272
    off_axis_deg: 5.334595868550515
    tremor: 0.045953539534548934
  label: sequence
  faults: []
- name: cylinder-sequence-twist-down
  object:
    shape: cylinder
    mass: 0.10358757350879699
    friction: 0.6168738599379163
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
    magnitude: 0.02538731467249349
    onset: 0.5
    duration: 1.1035430112218891
    rise: 0.47983225479069036
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 3.234831765991218
    onset: 2.403543011221889
    duration: 1.929133774374637
    rise: 0.5379713180471635
    off_axis_deg: 16.05705076071483
    tremor: 0.03154104556398968
  - kind: pull
    direction: back
    magnitude: 3.7103217417949836
    onset: 5.132676785596526
    duration: 1.7381691801100865
    rise: 0.7628354256997709
    off_axis_deg: 1.5826202496417574
    tremor: 0.047346567689804955
  label: sequence
  faults: []
- name: cylinder-sequence-twist-bump
  object:
    shape: cylinder
    mass: 0.14531088502577066
    friction: 1.3327711325118508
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
    magnitude: 0.026159307587559535
    onset: 0.5
    duration: 1.444818012425889
    rise: 0.5567790184098462
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: impulse
    direction: up
    magnitude: 3.7052672501178727
    onset: 2.744818012425889
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.5648180124258895
    duration: 1.8641303061424082
    rise: 0.41540407628260395
    off_axis_deg: 18.820487852408696
    tremor: 0.05845548629613531
  label: sequence
  faults: []
- name: cylinder-sequence-bump-front
  object:
    shape: cylinder
    mass: 0.4674389408931479
    friction: 0.7720655915346218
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
    magnitude: 5.354806348301664
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 4.659559567069559
    onset: 1.32
    duration: 1.0419797293850388
    rise: 0.2230808832559104
    off_axis_deg: 12.14172173326859
    tremor: 0.04659299967243737
  - kind: pull
    direction: back
    magnitude: 3.9577530096670666
    onset: 3.161979729385039
    duration: 1.6049786127987853
    rise: 0.7793755863117067
    off_axis_deg: 16.88129469415057
    tremor: 0.05997555853392316
  label: sequence
  faults: []
- name: cylinder-sequence-bump-up
  object:
    shape: cylinder
    mass: 0.34444358641338996
    friction: 0.9947529920481633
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
    magnitude: 5.149664904843613
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 1.1162476400951782
    onset: 1.32
    duration: 1.8273064880517855
    rise: 0.6275136574499438
    off_axis_deg: 11.621291786215433
    tremor: 0.03265332882351209
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.947306488051786
    duration: 1.7047427489685383
    rise: 0.7227879833238535
    off_axis_deg: 2.750910853099968
    tremor: 0.050767053897513036
  label: sequence
  faults: []
- name: cylinder-sequence-bump-down
  object:
    shape: cylinder
    mass: 0.1120843531769988
    friction: 0.9132683724007814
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
    magnitude: 9.089142257460207
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 4.402849068943236
    onset: 1.32
    duration: 1.9342879396824977
    rise: 0.6608460270284529
    off_axis_deg: 13.053691266778557
    tremor: 0.0030861701645546183
  - kind: pull
    direction: back
    magnitude: 3.247832084589626
    onset: 4.054287939682498
    duration: 1.076310996656604
    rise: 0.26827532349049227
    off_axis_deg: 8.15941504996226
    tremor: 0.046454038102266074
  label: sequence
  faults: []
- name: cylinder-sequence-bump-twist
  object:
    shape: cylinder
    mass: 0.23690612663863003
    friction: 1.0751028411800023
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
    magnitude: 3.627356483460328
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: torque
    axis: -pitch
    magnitude: 0.03914353282689114
    onset: 1.32
    duration: 1.250428945743568
    rise: 0.5286986817673011
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.3704289457435683
    duration: 1.4187759583176247
    rise: 0.5166365578690493
    off_axis_deg: 19.495292525268923
    tremor: 0.009975422275693395
  label: sequence
  faults: []
- name: octagonal_prism-back-0
  object:
    shape: octagonal_prism
    mass: 0.1508771838316627
    friction: 1.1945936472956964
  sensor_noise: 1.7158875763711778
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
    magnitude: 2.3984318234009665
    onset: 0.5
    duration: 1.3900505194381416
    rise: 0.4293292020852445
    off_axis_deg: 9.118359974427758
    tremor: 0.06909992840276577
  label: back
  faults: []
- name: octagonal_prism-back-1
  object:
    shape: octagonal_prism
    mass: 0.17704060438184444
    friction: 1.4188464173910296
  sensor_noise: 1.466526689782681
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
    magnitude: 4.354709653348165
    onset: 0.5
    duration: 1.708161394185359
    rise: 0.39718874428682593
    off_axis_deg: 12.049175058487538
    tremor: 0.01072030790785295
  label: back
  faults: []
- name: octagonal_prism-back-2
  object:
    shape: octagonal_prism
    mass: 0.19407296032592042
    friction: 1.4198314079869485
  sensor_noise: 0.8828279743464957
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
    magnitude: 2.745379894426679
    onset: 0.5
    duration: 1.8856558617452763
    rise: 0.39919351834787253
    off_axis_deg: 18.278388365595685
    tremor: 0.014729094888699867
  label: back
  faults: []
- name: octagonal_prism-back-3
  object:
    shape: octagonal_prism
    mass: 0.350672356121995
    friction: 0.5559513433427707
  sensor_noise: 1.0928896631552638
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
    magnitude: 1.734381802168969
    onset: 0.5
    duration: 1.4373005590174421
    rise: 0.32963944008942914
    off_axis_deg: 8.383523107606312
    tremor: 0.02832929756030511
  label: back
  faults: []
- name: octagonal_prism-back-4
  object:
    shape: octagonal_prism
    mass: 0.41164405617584837
    friction: 0.6360342563588777
  sensor_noise: 0.9690951177228567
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
    magnitude: 2.1043932149014943
    onset: 0.5
    duration: 1.4450650397358797
    rise: 0.3938275001533562
    off_axis_deg: 5.536503725730508
    tremor: 0.06084726389069478
  label: back
  faults: []
- name: octagonal_prism-back-5
  object:
    shape: octagonal_prism
    mass: 0.37493198311002873
    friction: 0.840663483959219
  sensor_noise: 1.855027192008684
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
    magnitude: 4.007865620067063
    onset: 0.5
    duration: 1.6373670187023517
    rise: 0.25007100161006424
    off_axis_deg: 11.193277151956595
    tremor: 0.01780167629368046
  label: back
  faults: []
- name: octagonal_prism-back-6
  object:
    shape: octagonal_prism
    mass: 0.27728339795252427
    friction: 0.5995022872939225
  sensor_noise: 1.6747956930837495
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
    magnitude: 2.9159296287357983
    onset: 0.5
    duration: 1.9428327526022457
    rise: 0.694629736612866
    off_axis_deg: 16.456040501052563
    tremor: 0.07322798402481957
  label: back
  faults: []
- name: octagonal_prism-back-7
  object:
    shape: octagonal_prism
    mass: 0.49895708498307517
    friction: 1.285563928493596
  sensor_noise: 1.0874812659901851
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
    magnitude: 3.6592392699677916
    onset: 0.5
    duration: 1.5321431374644563
    rise: 0.5328319546269038
    off_axis_deg: 0.06569307065476648
    tremor: 0.008946969630480854
  label: back
  faults: []
- name: octagonal_prism-back-8
  object:
    shape: octagonal_prism
    mass: 0.12492753041640096
    friction: 0.8874336471343055
  sensor_noise: 1.8851110978561771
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
    magnitude: 4.4684748676035975
    onset: 0.5
    duration: 1.7387235897867523
    rise: 0.7336570833796843
    off_axis_deg: 12.6712999557599
    tremor: 0.0067186508736741596
  label: back
  faults: []
- name: octagonal_prism-back-9
  object:
    shape: octagonal_prism
    mass: 0.4864533404210919
    friction: 0.9689804678389773
  sensor_noise: 1.8350249944345973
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
    magnitude: 4.630473926255567
    onset: 0.5
    duration: 1.7422602958606734
    rise: 0.3921113476444962
    off_axis_deg: 8.58073147338456
    tremor: 0.03496583479022933
  label: back
  faults: []
- name: octagonal_prism-back-10
  object:
    shape: octagonal_prism
    mass: 0.2526084483031311
    friction: 1.4600304012370942
  sensor_noise: 1.5435988874291298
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
    magnitude: 2.332805799608201
    onset: 0.5
    duration: 1.4361887751650624
    rise: 0.346351410950357
    off_axis_deg: 18.852542401989826
    tremor: 0.04395511808954292
  label: back
  faults: []
- name: octagonal_prism-back-11
  object:
    shape: octagonal_prism
    mass: 0.27078304001857373
    friction: 1.0426078710545104
  sensor_noise: 1.1693132382553255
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
    magnitude: 3.574773956845004
    onset: 0.5
    duration: 1.6235201574625333
    rise: 0.6908735261547533
    off_axis_deg: 16.86422534711809
    tremor: 0.056727390781240866
  label: back
  faults: []
- name: octagonal_prism-back-12
  object:
    shape: octagonal_prism
    mass: 0.2702848814208471
    friction: 0.9544286834342798
  sensor_noise: 1.0417287825171617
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
    magnitude: 3.672628244291763
    onset: 0.5
    duration: 1.621140632223388
    rise: 0.6576967272662335
    off_axis_deg: 9.892131667485929
    tremor: 0.05482129830765697
  label: back
  faults: []
- name: octagonal_prism-back-13
  object:
    shape: octagonal_prism
    mass: 0.16179185094210569
    friction: 1.1333963769474238
  sensor_noise: 0.9113458871796667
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
    magnitude: 4.696049881624998
    onset: 0.5
    duration: 1.6603398535649572
    rise: 0.25194707797975285
    off_axis_deg: 1.5838505185746943
    tremor: 0.07434511309727948
  label: back
  faults: []
- name: octagonal_prism-back-14
  object:
    shape: octagonal_prism
    mass: 0.14791939065631884
    friction: 0.5496964229317156
  sensor_noise: 1.9670394550326433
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
    magnitude: 4.2789209202200595
    onset: 0.5
    duration: 1.7825526053231064
    rise: 0.41026897433374493
    off_axis_deg: 6.285576241414881
    tremor: 0.06840029773512263
  label: back
  faults: []
- name: octagonal_prism-back-15
  object:
    shape: octagonal_prism
    mass: 0.0776315732867978
    friction: 0.5183871419892911
  sensor_noise: 0.7214153118832707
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
    magnitude: 2.0482414922833647
    onset: 0.5
    duration: 1.8378117621081476
    rise: 0.554468948412366
    off_axis_deg: 11.637235718656214
    tremor: 0.07269266128274088
  label: back
  faults: []
- name: octagonal_prism-back-16
  object:
    shape: octagonal_prism
    mass: 0.44195492045666224
    friction: 1.3376183198885436
  sensor_noise: 1.6945849166136737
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
    magnitude: 4.646582921390546
    onset: 0.5
    duration: 1.3947024018103515
    rise: 0.5673200520595567
    off_axis_deg: 0.09054955084313088
    tremor: 0.05163196346519558
  label: back
  faults: []
- name: octagonal_prism-back-17
  object:
    shape: octagonal_prism
    mass: 0.27428800843746365
    friction: 1.2620435096214502
  sensor_noise: 0.9657986645005021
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
    magnitude: 4.027498381928931
    onset: 0.5
    duration: 1.5262319507821691
    rise: 0.23299819259158183
    off_axis_deg: 1.521522986940802
    tremor: 0.004359069623343857
  label: back
  faults: []
- name: octagonal_prism-back-18
  object:
    shape: octagonal_prism
    mass: 0.13427625687542494
    friction: 0.7997361188849454
  sensor_noise: 1.198087441136063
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
    magnitude: 4.959462658667245
    onset: 0.5
    duration: 1.5216615752110205
    rise: 0.37467281088696225
    off_axis_deg: 13.381629638185528
    tremor: 0.03308269352226709
  label: back
  faults: []
- name: octagonal_prism-back-19
  object:
    shape: octagonal_prism
    mass: 0.15576870924803912
    friction: 1.05836742839917
  sensor_noise: 0.8476986914515721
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
    magnitude: 1.746388661741702
    onset: 0.5
    duration: 1.401697242771991
    rise: 0.33705826219707447
    off_axis_deg: 4.8086690159131384
    tremor: 0.03369341330004682
  label: back
  faults: []
- name: octagonal_prism-back-20
  object:
    shape: octagonal_prism
    mass: 0.23324881528186292
    friction: 0.7698987418015699
  sensor_noise: 0.7010912836145501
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
    magnitude: 2.8990691715564325
    onset: 0.5
    duration: 1.3649815498444786
    rise: 0.32165687373906515
    off_axis_deg: 16.167369061653098
    tremor: 0.03431339718280595
  label: back
  faults: []
- name: octagonal_prism-back-21
  object:
    shape: octagonal_prism
    mass: 0.2843606497821903
    friction: 0.9037414190921943
  sensor_noise: 0.9834339691825376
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
    magnitude: 3.7916760547630206
    onset: 0.5
    duration: 1.5998362263055048
    rise: 0.6325733314883566
    off_axis_deg: 0.6966922017020005
    tremor: 0.04379977056004513
  label: back
  faults: []
- name: octagonal_prism-back-22
  object:
    shape: octagonal_prism
    mass: 0.4146130885665249
    friction: 1.1916325829727568
  sensor_noise: 1.6447856893847648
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
    magnitude: 1.3469888984972904
    onset: 0.5
    duration: 1.8741460481673522
    rise: 0.5499925723619921
    off_axis_deg: 14.345351646405895
    tremor: 0.058543899761975667
  label: back
  faults: []
- name: octagonal_prism-back-23
  object:
    shape: octagonal_prism
    mass: 0.2951683910401575
    friction: 0.7151851714747139
  sensor_noise: 0.7476068223859944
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
    magnitude: 1.046576799569244
    onset: 0.5
    duration: 1.6456030410601925
    rise: 0.3287607132130199
    off_axis_deg: 10.754975388246518
    tremor: 0.0006075762414493991
  label: back
  faults: []
- name: octagonal_prism-front-0
  object:
    shape: octagonal_prism
    mass: 0.3025057318959577
    friction: 1.0324216187064215
  sensor_noise: 0.7458638190752414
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
    magnitude: 3.457116591242468
    onset: 0.5
    duration: 1.5405390235316696
    rise: 0.6708935907716017
    off_axis_deg: 14.645684881427844
    tremor: 0.038451896735463696
  label: front
  faults: []
- name: octagonal_prism-front-1
  object:
    shape: octagonal_prism
    mass: 0.3900624239617725
    friction: 0.7821457292338403
  sensor_noise: 1.6668520178677158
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
    magnitude: 4.698095456036748
    onset: 0.5
    duration: 1.6285317253542333
    rise: 0.4170088985620777
    off_axis_deg: 18.333056398405116
    tremor: 0.07785495644641696
  label: front
  faults: []
- name: octagonal_prism-front-2
  object:
    shape: octagonal_prism
    mass: 0.18619183422308966
    friction: 1.063789832190683
  sensor_noise: 1.7471914486008424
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
    magnitude: 2.94831528595064
    onset: 0.5
    duration: 1.7255678943740358
    rise: 0.7447856237169896
    off_axis_deg: 15.160930826458578
    tremor: 0.008765130425774448
  label: front
  faults: []
- name: octagonal_prism-front-3
  object:
    shape: octagonal_prism
    mass: 0.12158394559671247
    friction: 1.0941560261582661
  sensor_noise: 1.1564109073901634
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
    magnitude: 2.4270325523414895
    onset: 0.5
    duration: 2.1864313493708885
    rise: 0.7099908656359708
    off_axis_deg: 5.339954174639412
    tremor: 0.0511693907858752
  label: front
  faults: []
- name: octagonal_prism-front-4
  object:
    shape: octagonal_prism
    mass: 0.34560010425618387
    friction: 0.6272892403677504
  sensor_noise: 0.5425713726196447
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
    magnitude: 1.0704505895388103
    onset: 0.5
    duration: 1.4182390052028229
    rise: 0.4914123488605432
    off_axis_deg: 10.467586352739282
    tremor: 0.04666938626504008
  label: front
  faults: []
- name: octagonal_prism-front-5
  object:
    shape: octagonal_prism
    mass: 0.27891408947315716
    friction: 0.8869243927551167
  sensor_noise: 1.9898233415851472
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
    magnitude: 1.780237307228528
    onset: 0.5
    duration: 1.9246355392150543
    rise: 0.4846913975131639
    off_axis_deg: 6.264092388662828
    tremor: 0.006761407723615145
  label: front
  faults: []
- name: octagonal_prism-front-6
  object:
    shape: octagonal_prism
    mass: 0.32636417508169113
    friction: 1.2466295978106219
  sensor_noise: 1.7675120205289472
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
    magnitude: 3.5810562263801438
    onset: 0.5
    duration: 1.3739357155027216
    rise: 0.28898616501591273
    off_axis_deg: 8.132868674114668
    tremor: 0.05377383573722686
  label: front
  faults: []
- name: octagonal_prism-front-7
  object:
    shape: octagonal_prism
    mass: 0.250681289026079
    friction: 1.034459317415096
  sensor_noise: 1.5260979494038662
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
    magnitude: 3.9119653294789534
    onset: 0.5
    duration: 2.034318602905456
    rise: 0.6477371522587947
    off_axis_deg: 4.5031153550298715
    tremor: 0.02639592163370379
  label: front
  faults: []
- name: octagonal_prism-front-8
  object:
    shape: octagonal_prism
    mass: 0.13164014625738907
    friction: 1.4689607115480787
  sensor_noise: 1.638934025515119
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
    magnitude: 4.995469168984594
    onset: 0.5
    duration: 1.2451980360670878
    rise: 0.37826074164040224
    off_axis_deg: 17.95359597232464
    tremor: 0.00861903887223324
  label: front
  faults: []
- name: octagonal_prism-front-9
  object:
    shape: octagonal_prism
    mass: 0.275000199994713
    friction: 1.2371367830581308
  sensor_noise: 1.9987738983824306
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
    magnitude: 4.0666745398655735
    onset: 0.5
    duration: 1.3309291998549992
    rise: 0.33285334817697526
    off_axis_deg: 8.964731580970287
    tremor: 0.059712821373438967
  label: front
  faults: []
- name: octagonal_prism-front-10
  object:
    shape: octagonal_prism
    mass: 0.153292716209983
    friction: 0.9985176037779182
  sensor_noise: 1.5174204345856244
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
    magnitude: 3.3892175830838545
    onset: 0.5
    duration: 1.4379410479991421
    rise: 0.2998521532655376
    off_axis_deg: 13.52951770351089
    tremor: 0.029266671766612067
  label: front
  faults: []
- name: octagonal_prism-front-11
  object:
    shape: octagonal_prism
    mass: 0.439004387363993
    friction: 1.0813615251269848
  sensor_noise: 1.5715064634113998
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
    magnitude: 4.038138118698024
    onset: 0.5
    duration: 1.8399140095446755
    rise: 0.3607712431240192
    off_axis_deg: 9.66273180524173
    tremor: 0.014943923572719823
  label: front
  faults: []
- name: octagonal_prism-front-12
  object:
    shape: octagonal_prism
    mass: 0.4191956827093244
    friction: 0.7274840491412616
  sensor_noise: 1.0195965621338055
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
    magnitude: 3.5525717029459916
    onset: 0.5
    duration: 1.8914034794215486
    rise: 0.4800881233265226
    off_axis_deg: 8.67082350037964
    tremor: 0.010961457374732149
  label: front
  faults: []
- name: octagonal_prism-front-13
  object:
    shape: octagonal_prism
    mass: 0.4616237765134523
    friction: 1.3700371666954219
  sensor_noise: 1.6893100917546517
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
    magnitude: 4.590128519945639
    onset: 0.5
    duration: 1.3067513139011346
    rise: 0.4246553730606039
    off_axis_deg: 13.447377547740754
    tremor: 0.01969873098145656
  label: front
  faults: []
- name: octagonal_prism-front-14
  object:
    shape: octagonal_prism
    mass: 0.19366975686896515
    friction: 0.9734535674083237
  sensor_noise: 0.5422432701067379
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
    magnitude: 1.4868023320932542
    onset: 0.5
    duration: 2.011085138391611
    rise: 0.7876655228399598
    off_axis_deg: 7.191598978990799
    tremor: 0.03685684861453081
  label: front
  faults: []
- name: octagonal_prism-front-15
  object:
    shape: octagonal_prism
    mass: 0.22719000419307178
    friction: 1.4428638091420527
  sensor_noise: 1.7842294886452252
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
    magnitude: 2.675784508173963
    onset: 0.5
    duration: 2.0058903361539615
    rise: 0.5712590421632644
    off_axis_deg: 15.287081240667664
    tremor: 0.07513214952384083
  label: front
  faults: []
- name: octagonal_prism-front-16
  object:
    shape: octagonal_prism
    mass: 0.2310070389476424
    friction: 0.8763670424775227
  sensor_noise: 1.0895379847533633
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
    magnitude: 4.319653551113264
    onset: 0.5
    duration: 1.673695010705989
    rise: 0.7281319686648362
    off_axis_deg: 16.95944104869813
    tremor: 0.0035130644372650456
  label: front
  faults: []
- name: octagonal_prism-front-17
  object:
    shape: octagonal_prism
    mass: 0.2517266039839345
    friction: 0.673502603550121
  sensor_noise: 0.8332519783769152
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
    magnitude: 1.9184785222134377
    onset: 0.5
    duration: 1.5698795596690274
    rise: 0.28105161161723735
    off_axis_deg: 8.447981502029847
    tremor: 0.02720796239785412
  label: front
  faults: []
- name: octagonal_prism-front-18
  object:
    shape: octagonal_prism
    mass: 0.4710328746755563
    friction: 0.8610554699644175
  sensor_noise: 0.8032198914478335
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
    magnitude: 4.032866576683546
    onset: 0.5
    duration: 1.0444828097438759
    rise: 0.23715084018926902
    off_axis_deg: 15.394390313738214
    tremor: 0.04158114257595829
  label: front
  faults: []
- name: octagonal_prism-front-19
  object:
    shape: octagonal_prism
    mass: 0.1421275802528553
    friction: 0.8791666017617498
  sensor_noise: 0.9924810618589393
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
    magnitude: 1.1795485681215196
    onset: 0.5
    duration: 1.508801792462985
    rise: 0.5871339832268443
    off_axis_deg: 1.1030832337916374
    tremor: 0.007515458378420279
  label: front
  faults: []
- name: octagonal_prism-front-20
  object:
    shape: octagonal_prism
    mass: 0.15908719567398716
    friction: 1.0157392338242959
  sensor_noise: 1.647935983785531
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
    magnitude: 4.4964933269745835
    onset: 0.5
    duration: 1.350860873608297
    rise: 0.5276511068158656
    off_axis_deg: 5.152460563811879
    tremor: 0.0658013558837986
  label: front
  faults: []
- name: octagonal_prism-front-21
  object:
    shape: octagonal_prism
    mass: 0.3466242910667823
    friction: 1.010756828067132
  sensor_noise: 0.8850060648413351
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
    magnitude: 2.293316358903553
    onset: 0.5
    duration: 1.7135251366988244
    rise: 0.6694694267927008
    off_axis_deg: 19.01910381583885
    tremor: 0.033731298348989934
  label: front
  faults: []
- name: octagonal_prism-front-22
  object:
    shape: octagonal_prism
    mass: 0.3787778161164716
    friction: 1.4670408694899701
  sensor_noise: 0.5778086234996527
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
    magnitude: 1.2052971684491207
    onset: 0.5
    duration: 1.575909280784728
    rise: 0.23847713899916861
    off_axis_deg: 1.0041095107214626
    tremor: 0.004921822800753421
  label: front
  faults: []
- name: octagonal_prism-front-23
  object:
    shape: octagonal_prism
    mass: 0.05329361461584836
    friction: 0.6038741342912288
  sensor_noise: 1.7102567002355629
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
    magnitude: 3.809840068625519
    onset: 0.5
    duration: 1.9008054909895649
    rise: 0.43425622991595986
    off_axis_deg: 5.18571963345031
    tremor: 0.026906647060326527
  label: front
  faults: []
- name: octagonal_prism-up-0
  object:
    shape: octagonal_prism
    mass: 0.2699290802146524
    friction: 1.2766827678032817
  sensor_noise: 1.60690598392676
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
    magnitude: 2.116534356873431
    onset: 0.5
    duration: 1.697943175743138
    rise: 0.7137871680161145
    off_axis_deg: 12.275203647027631
    tremor: 0.029892500382136235
  label: up
  faults: []
- name: octagonal_prism-up-1
  object:
    shape: octagonal_prism
    mass: 0.3352203007626349
    friction: 0.6743168969489102
  sensor_noise: 1.43182090228847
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
    magnitude: 4.235781192333458
    onset: 0.5
    duration: 1.233272795666401
    rise: 0.2942662788601958
    off_axis_deg: 0.8214529682797478
    tremor: 0.01006233413381919
  label: up
  faults: []
- name: octagonal_prism-up-2
  object:
    shape: octagonal_prism
    mass: 0.46487856926779286
    friction: 1.361294278225993
  sensor_noise: 0.9650852067652218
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
    magnitude: 4.439002697262124
    onset: 0.5
    duration: 1.2394211307631218
    rise: 0.2433688558736585
    off_axis_deg: 5.174089066240599
    tremor: 0.011579832537651314
  label: up
  faults: []
- name: octagonal_prism-up-3
  object:
    shape: octagonal_prism
    mass: 0.4268260142889622
    friction: 0.6480876341873346
  sensor_noise: 0.7568506714422416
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
    magnitude: 1.6417270641934163
    onset: 0.5
    duration: 1.2233827082925297
    rise: 0.27368077103926636
    off_axis_deg: 16.846016443740716
    tremor: 0.03402144669586392
  label: up
  faults: []
- name: octagonal_prism-up-4
  object:
    shape: octagonal_prism
    mass: 0.22509646467507227
    friction: 1.2974867352883654
  sensor_noise: 0.8766760527815822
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
    magnitude: 2.9134236296161995
    onset: 0.5
    duration: 1.216065592003182
    rise: 0.27851240140656736
    off_axis_deg: 16.132214202427765
    tremor: 0.04597791396134542
  label: up
  faults: []
- name: octagonal_prism-up-5
  object:
    shape: octagonal_prism
    mass: 0.24100389017733986
    friction: 1.2875341365205264
  sensor_noise: 1.6327038595053485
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
    magnitude: 3.5298527993269517
    onset: 0.5
    duration: 1.5828813091235328
    rise: 0.7730309851431956
    off_axis_deg: 6.208869529101449
    tremor: 0.021359679224286072
  label: up
  faults: []
- name: octagonal_prism-up-6
  object:
    shape: octagonal_prism
    mass: 0.36794426362685745
    friction: 1.260747775818119
  sensor_noise: 1.0047972231928664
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
    magnitude: 1.8599028818223924
    onset: 0.5
    duration: 2.028634605119122
    rise: 0.7430597188419463
    off_axis_deg: 3.3701472924520193
    tremor: 0.04722292959606641
  label: up
  faults: []
- name: octagonal_prism-up-7
  object:
    shape: octagonal_prism
    mass: 0.2230294473852525
    friction: 0.8206267681061102
  sensor_noise: 0.8205891595046826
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
    magnitude: 3.400512300189254
    onset: 0.5
    duration: 1.5822917611022371
    rise: 0.7780723625883887
    off_axis_deg: 3.573867195643592
    tremor: 0.03423795383593355
  label: up
  faults: []
- name: octagonal_prism-up-8
  object:
    shape: octagonal_prism
    mass: 0.2535689010024424
    friction: 1.468095206942733
  sensor_noise: 0.506353941472093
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
    magnitude: 4.25738912524334
    onset: 0.5
    duration: 2.0136275459350066
    rise: 0.7517623893455203
    off_axis_deg: 13.185575761939068
    tremor: 0.01853882546881388
  label: up
  faults: []
- name: octagonal_prism-up-9
  object:
    shape: octagonal_prism
    mass: 0.2715474612315828
    friction: 0.6310778216520435
  sensor_noise: 0.5686915312740686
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
    magnitude: 3.3447078337429716
    onset: 0.5
    duration: 1.6151563492103214
    rise: 0.5691064472896223
    off_axis_deg: 9.83305072785579
    tremor: 0.04735544733523356
  label: up
  faults: []
- name: octagonal_prism-up-10
  object:
    shape: octagonal_prism
    mass: 0.37761257650145624
    friction: 0.700910272830267
  sensor_noise: 0.9378914348320745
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
    magnitude: 3.6061361674831613
    onset: 0.5
    duration: 1.8220149861745956
    rise: 0.428116553966989
    off_axis_deg: 9.21451905663368
    tremor: 0.06171004843381675
  label: up
  faults: []
- name: octagonal_prism-up-11
  object:
    shape: octagonal_prism
    mass: 0.48037619538300114
    friction: 1.2847085381713437
  sensor_noise: 1.9287950521552932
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
    magnitude: 3.2003820672816254
    onset: 0.5
    duration: 1.4140006219469563
    rise: 0.395148271343854
    off_axis_deg: 19.761066616358704
    tremor: 0.041439318643997726
  label: up
  faults: []
- name: octagonal_prism-up-12
  object:
    shape: octagonal_prism
    mass: 0.3015771666108255
    friction: 0.8697256988403506
  sensor_noise: 0.9008055335785146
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
    magnitude: 3.505585747864789
    onset: 0.5
    duration: 2.041087654676089
    rise: 0.6625013994130732
    off_axis_deg: 12.178629698201144
    tremor: 0.04000975650610505
  label: up
  faults: []
- name: octagonal_prism-up-13
  object:
    shape: octagonal_prism
    mass: 0.3830804365827564
    friction: 0.6412846902098832
  sensor_noise: 1.0668105935922307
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
    magnitude: 1.3385398990657769
    onset: 0.5
    duration: 1.4704824940333436
    rise: 0.6333200449026783
    off_axis_deg: 4.808705614926967
    tremor: 0.01008086062877359
  label: up
  faults: []
- name: octagonal_prism-up-14
  object:
    shape: octagonal_prism
    mass: 0.25422084699165604
    friction: 0.9349785616604571
  sensor_noise: 1.1394519810707777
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
    magnitude: 1.878557818479258
    onset: 0.5
    duration: 1.8197784469400202
    rise: 0.709199943852209
    off_axis_deg: 16.666184954027152
    tremor: 0.07839034901363819
  label: up
  faults: []
- name: octagonal_prism-up-15
  object:
    shape: octagonal_prism
    mass: 0.4680768665403307
    friction: 0.7794654003581523
  sensor_noise: 0.8946009429651508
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
    magnitude: 2.298709081371106
    onset: 0.5
    duration: 1.4857151288004478
    rise: 0.5140694844612776
    off_axis_deg: 5.634816257899226
    tremor: 0.071642991952728
  label: up
  faults: []
- name: octagonal_prism-up-16
  object:
    shape: octagonal_prism
    mass: 0.12943065540159973
    friction: 0.9637273976511888
  sensor_noise: 0.7369680755948427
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
    magnitude: 2.6651720215733645
    onset: 0.5
    duration: 2.085463378881475
    rise: 0.6724879528638725
    off_axis_deg: 10.470459077383161
    tremor: 0.03399840082149943
  label: up
  faults: []
- name: octagonal_prism-up-17
  object:
    shape: octagonal_prism
    mass: 0.3986761772519343
    friction: 0.9681022298639048
  sensor_noise: 1.9438054480942761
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
    magnitude: 2.010471200995346
    onset: 0.5
    duration: 1.4025162957722537
    rise: 0.48236364162177264
    off_axis_deg: 3.8841355910629316
    tremor: 0.04656000467216459
  label: up
  faults: []
- name: octagonal_prism-up-18
  object:
    shape: octagonal_prism
    mass: 0.1104278337509832
    friction: 1.398171284272333
  sensor_noise: 0.9727111433602035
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
    magnitude: 4.965759081159716
    onset: 0.5
    duration: 1.4593754211360594
    rise: 0.6247773936962175
    off_axis_deg: 1.8294533305757499
    tremor: 0.055663911602918836
  label: up
  faults: []
- name: octagonal_prism-up-19
  object:
    shape: octagonal_prism
    mass: 0.17237326074805334
    friction: 1.3163414233696782
  sensor_noise: 1.1259555401087007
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
    magnitude: 1.8919046123240535
    onset: 0.5
    duration: 1.508279143851885
    rise: 0.5996802891630385
    off_axis_deg: 15.71274930347299
    tremor: 0.07434409457649743
  label: up
  faults: []
- name: octagonal_prism-up-20
  object:
    shape: octagonal_prism
    mass: 0.33592100453020046
    friction: 0.8642133897367072
  sensor_noise: 1.036716391566006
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
    magnitude: 4.541048383035211
    onset: 0.5
    duration: 1.7085780966932764
    rise: 0.5195567017107183
    off_axis_deg: 5.852987036495447
    tremor: 0.07920339053124856
  label: up
  faults: []
- name: octagonal_prism-up-21
  object:
    shape: octagonal_prism
    mass: 0.315929947328345
    friction: 0.866235114044652
  sensor_noise: 1.7015935169282521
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
    magnitude: 4.738526639934487
    onset: 0.5
    duration: 1.2399194467471193
    rise: 0.3407082445996369
    off_axis_deg: 16.14309337211418
    tremor: 0.07323355729499081
  label: up
  faults: []
- name: octagonal_prism-up-22
  object:
    shape: octagonal_prism
    mass: 0.4310800240225226
    friction: 1.3216996876842007
  sensor_noise: 0.6011513689634123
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
    magnitude: 1.7059240686716688
    onset: 0.5
    duration: 1.9440150888132235
    rise: 0.5441655058159729
    off_axis_deg: 1.0167431158555673
    tremor: 0.05396220197457869
  label: up
  faults: []
- name: octagonal_prism-up-23
  object:
    shape: octagonal_prism
    mass: 0.4890141099064579
    friction: 0.772264583610096
  sensor_noise: 1.5199324130749732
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
    magnitude: 4.933657445790152
    onset: 0.5
    duration: 1.5646979980594264
    rise: 0.40377312207054517
    off_axis_deg: 4.398569199247644
    tremor: 0.0663864240757607
  label: up
  faults: []
- name: octagonal_prism-down-0
  object:
    shape: octagonal_prism
    mass: 0.40816149833189935
    friction: 0.8507987037188389
  sensor_noise: 0.7067243980031288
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
    magnitude: 4.403292137374591
    onset: 0.5
    duration: 1.9935180534790353
    rise: 0.5918335125728189
    off_axis_deg: 14.609979019194242
    tremor: 0.018440609991677626
  label: down
  faults: []
- name: octagonal_prism-down-1
  object:
    shape: octagonal_prism
    mass: 0.2256682430902635
    friction: 0.8876883046799268
  sensor_noise: 1.0941427095853773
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
    magnitude: 2.2837518300354303
    onset: 0.5
    duration: 1.6780236374434425
    rise: 0.6091092761902049
    off_axis_deg: 9.091069923168124
    tremor: 0.05375413327280096
  label: down
  faults: []
- name: octagonal_prism-down-2
  object:
    shape: octagonal_prism
    mass: 0.24300564449507167
    friction: 0.7393120767152432
  sensor_noise: 1.3313667398557025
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
    magnitude: 4.664601972959295
    onset: 0.5
    duration: 1.1694841824792168
    rise: 0.2579333375722058
    off_axis_deg: 1.10394846730276
    tremor: 0.005399007452978424
  label: down
  faults: []
- name: octagonal_prism-down-3
  object:
    shape: octagonal_prism
    mass: 0.35157016458349366
    friction: 1.484090129575021
  sensor_noise: 0.8761548585090786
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
    magnitude: 2.0165121489299014
    onset: 0.5
    duration: 1.6588856579615159
    rise: 0.7989630664523473
    off_axis_deg: 10.241160254361787
    tremor: 0.06251602386333704
  label: down
  faults: []
- name: octagonal_prism-down-4
  object:
    shape: octagonal_prism
    mass: 0.2401987382941736
    friction: 1.1605847608680742
  sensor_noise: 0.7715330937594309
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
    magnitude: 1.6167239630249495
    onset: 0.5
    duration: 1.379622315810127
    rise: 0.47956552852390694
    off_axis_deg: 2.6384850534275905
    tremor: 0.03839160082435927
  label: down
  faults: []
- name: octagonal_prism-down-5
  object:
    shape: octagonal_prism
    mass: 0.44163954610049194
    friction: 0.7384505428463102
  sensor_noise: 0.511536799896214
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
    magnitude: 4.877317740243869
    onset: 0.5
    duration: 2.2351255376166215
    rise: 0.7569615128876994
    off_axis_deg: 5.768710019537211
    tremor: 0.0633085000962115
  label: down
  faults: []
- name: octagonal_prism-down-6
  object:
    shape: octagonal_prism
    mass: 0.3436784043597948
    friction: 1.3224753155810283
  sensor_noise: 1.4177982398669022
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
    magnitude: 1.638213571375684
    onset: 0.5
    duration: 1.1435509599810956
    rise: 0.24377885814751296
    off_axis_deg: 15.74694356042965
    tremor: 0.009824675946666455
  label: down
  faults: []
- name: octagonal_prism-down-7
  object:
    shape: octagonal_prism
    mass: 0.23188229629211332
    friction: 0.6652824811324612
  sensor_noise: 1.962516902542514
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
    magnitude: 4.4439193809463164
    onset: 0.5
    duration: 1.7836181532067126
    rise: 0.5139001528424598
    off_axis_deg: 15.887889026349901
    tremor: 0.03195806696360117
  label: down
  faults: []
- name: octagonal_prism-down-8
  object:
    shape: octagonal_prism
    mass: 0.14993915420409226
    friction: 1.2434884009624605
  sensor_noise: 1.9159450855318636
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
    magnitude: 3.7843820177786527
    onset: 0.5
    duration: 1.6349911765910399
    rise: 0.3102916674091864
    off_axis_deg: 11.023678993813524
    tremor: 0.07416297364083549
  label: down
  faults: []
- name: octagonal_prism-down-9
  object:
    shape: octagonal_prism
    mass: 0.13636523255203478
    friction: 1.2084136838956259
  sensor_noise: 1.074571619437752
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
    magnitude: 3.1466104640616397
    onset: 0.5
    duration: 1.715311306426451
    rise: 0.6118960450065956
    off_axis_deg: 9.272357830597542
    tremor: 0.05284048323635295
  label: down
  faults: []
- name: octagonal_prism-down-10
  object:
    shape: octagonal_prism
    mass: 0.09793366408760418
    friction: 0.63645225629408
  sensor_noise: 1.3289779966319848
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
    magnitude: 4.531586910528143
    onset: 0.5
    duration: 1.2626490120556881
    rise: 0.20215532383870927
    off_axis_deg: 10.354652796189301
    tremor: 0.06621015278920692
  label: down
  faults: []
- name: octagonal_prism-down-11
  object:
    shape: octagonal_prism
    mass: 0.3437709720759074
    friction: 1.0010239190711137
  sensor_noise: 1.3720847966298333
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
    magnitude: 2.8697649731514883
    onset: 0.5
    duration: 1.6738495840532992
    rise: 0.3549343870229519
    off_axis_deg: 7.048086491845311
    tremor: 0.0064016971437034975
  label: down
  faults: []
- name: octagonal_prism-down-12
  object:
    shape: octagonal_prism
    mass: 0.15814472737154583
    friction: 1.0859327900048072
  sensor_noise: 1.7154111181692924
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
    magnitude: 2.2763899475208156
    onset: 0.5
    duration: 1.6019122385869151
    rise: 0.4146375112591218
    off_axis_deg: 14.444477407421454
    tremor: 0.018090031103063016
  label: down
  faults: []
- name: octagonal_prism-down-13
  object:
    shape: octagonal_prism
    mass: 0.47009625995270754
    friction: 0.9041086904667809
  sensor_noise: 1.5777349256761999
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
    magnitude: 3.6022135855979203
    onset: 0.5
    duration: 1.8321548574350333
    rise: 0.7296530508598551
    off_axis_deg: 11.447887175149605
    tremor: 0.07613018302797434
  label: down
  faults: []
- name: octagonal_prism-down-14
  object:
    shape: octagonal_prism
    mass: 0.14158067888371673
    friction: 0.5038747668462884
  sensor_noise: 1.218941783293996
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
    magnitude: 3.8700768787384794
    onset: 0.5
    duration: 1.6849356675296119
    rise: 0.2995010416344015
    off_axis_deg: 11.382895575504268
    tremor: 0.07857418829379009
  label: down
  faults: []
- name: octagonal_prism-down-15
  object:
    shape: octagonal_prism
    mass: 0.3319994235678384
    friction: 0.8421818391264192
  sensor_noise: 1.881607725248427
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
    magnitude: 3.473992483983056
    onset: 0.5
    duration: 1.9783804635431563
    rise: 0.5277423456051809
    off_axis_deg: 2.2223810019527557
    tremor: 0.040330254852101455
  label: down
  faults: []
- name: octagonal_prism-down-16
  object:
    shape: octagonal_prism
    mass: 0.22976142014696416
    friction: 0.5366208809513896
  sensor_noise: 1.391750677508603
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
    magnitude: 2.2378222983053018
    onset: 0.5
    duration: 1.712628001735813
    rise: 0.7466089383106838
    off_axis_deg: 10.006810242477282
    tremor: 0.03247163776820926
  label: down
  faults: []
- name: octagonal_prism-down-17
  object:
    shape: octagonal_prism
    mass: 0.0994246463727822
    friction: 0.6565976104481387
  sensor_noise: 1.5851893254479401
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
    magnitude: 3.03025268311946
    onset: 0.5
    duration: 1.7162868776310556
    rise: 0.6012856946004155
    off_axis_deg: 3.509651472275941
    tremor: 0.0670710248701072
  label: down
  faults: []
- name: octagonal_prism-down-18
  object:
    shape: octagonal_prism
    mass: 0.4083102796184064
    friction: 1.293679879248074
  sensor_noise: 0.5198548297647196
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
    magnitude: 2.4292608100994397
    onset: 0.5
    duration: 1.5185476636892639
    rise: 0.6740500758315238
    off_axis_deg: 2.9897252802301177
    tremor: 0.058519493849312224
  label: down
  faults: []
- name: octagonal_prism-down-19
  object:
    shape: octagonal_prism
    mass: 0.11947920961498956
    friction: 1.0240588097155956
  sensor_noise: 1.5518064652816066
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
    magnitude: 1.7843863688252224
    onset: 0.5
    duration: 1.9018908124101082
    rise: 0.5795577777273309
    off_axis_deg: 10.79635942932594
    tremor: 0.042971716949552125
  label: down
  faults: []
- name: octagonal_prism-down-20
  object:
    shape: octagonal_prism
    mass: 0.14118106387267282
    friction: 0.5112163821196476
  sensor_noise: 1.106047842773236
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
    magnitude: 4.594360827855903
    onset: 0.5
    duration: 1.7652846250922976
    rise: 0.29739868078892523
    off_axis_deg: 8.23109448612615
    tremor: 0.00771164995679082
  label: down
  faults: []
- name: octagonal_prism-down-21
  object:
    shape: octagonal_prism
    mass: 0.42384432953014456
    friction: 1.4785337154447928
  sensor_noise: 1.2854404209622483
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
    magnitude: 3.3504193635109822
    onset: 0.5
    duration: 1.852196271058842
    rise: 0.6239883283179886
    off_axis_deg: 10.501175087963173
    tremor: 0.06703844148904764
  label: down
  faults: []
- name: octagonal_prism-down-22
  object:
    shape: octagonal_prism
    mass: 0.2844345363855325
    friction: 1.4877895996169865
  sensor_noise: 0.8591532665863025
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
    magnitude: 4.042712939982333
    onset: 0.5
    duration: 1.9603102421510308
    rise: 0.4913488554666177
    off_axis_deg: 18.170381554715398
    tremor: 0.05085940824482716
  label: down
  faults: []
- name: octagonal_prism-down-23
  object:
    shape: octagonal_prism
    mass: 0.46684427019430297
    friction: 0.5231429147479977
  sensor_noise: 1.5603970498795057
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
    magnitude: 4.698770442994469
    onset: 0.5
    duration: 1.771838928291985
    rise: 0.692778379158832
    off_axis_deg: 5.967061529948268
    tremor: 0.01101313927664223
  label: down
  faults: []
- name: octagonal_prism-joint_grasp-0
  object:
    shape: octagonal_prism
    mass: 0.25410986034576893
    friction: 0.5483436065336612
  sensor_noise: 1.4848518438485583
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.11907327996331062
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03858696200926873
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-1
  object:
    shape: octagonal_prism
    mass: 0.4952178991287359
    friction: 0.9606190483964859
  sensor_noise: 1.9793534225808762
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.31926389820755186
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09416014481365702
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-2
  object:
    shape: octagonal_prism
    mass: 0.12718345669532072
    friction: 0.5274951033138466
  sensor_noise: 1.906688298067968
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.21530335815617502
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03795267880210994
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-3
  object:
    shape: octagonal_prism
    mass: 0.3045174467069409
    friction: 1.3129441897114065
  sensor_noise: 1.1785175388222988
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.24897186661808052
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05333183474788929
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-4
  object:
    shape: octagonal_prism
    mass: 0.13421944303265898
    friction: 0.940780630261965
  sensor_noise: 1.8184788765027124
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.41761468684998737
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.022824353779475982
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-5
  object:
    shape: octagonal_prism
    mass: 0.48019265236202435
    friction: 1.3406639200316255
  sensor_noise: 1.9087410009903967
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.31736098969147275
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.055841121224996876
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-6
  object:
    shape: octagonal_prism
    mass: 0.4519942100656865
    friction: 0.5740273694224437
  sensor_noise: 1.0549493299091381
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.43609729896764016
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.022529498442249735
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-7
  object:
    shape: octagonal_prism
    mass: 0.05424379702149682
    friction: 0.7388786477153844
  sensor_noise: 1.663622581799621
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.21768778951006518
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.052451343847402965
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-8
  object:
    shape: octagonal_prism
    mass: 0.11178196022101831
    friction: 0.5609964134823477
  sensor_noise: 1.5640425932913489
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.32517247092941803
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05133018993369734
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-9
  object:
    shape: octagonal_prism
    mass: 0.11361071505153889
    friction: 0.9868462313767414
  sensor_noise: 1.5003236682997878
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.25773737220822124
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05698455389589856
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-10
  object:
    shape: octagonal_prism
    mass: 0.38338802667203076
    friction: 0.8028514311514063
  sensor_noise: 1.6849698415097194
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.22150935621754841
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09616653386971305
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-11
  object:
    shape: octagonal_prism
    mass: 0.07524374124796922
    friction: 0.6083709913627771
  sensor_noise: 1.6594957327252937
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.36489963243380696
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08272635087258043
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-12
  object:
    shape: octagonal_prism
    mass: 0.3430218265837447
    friction: 1.478973890121429
  sensor_noise: 0.7912425119502517
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1966447443812221
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0768102157807791
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-13
  object:
    shape: octagonal_prism
    mass: 0.31999140583560237
    friction: 0.5492877221302054
  sensor_noise: 0.7812417311427867
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.47577223164710736
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07209261781455771
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-14
  object:
    shape: octagonal_prism
    mass: 0.11737829332877724
    friction: 0.6166933377623551
  sensor_noise: 1.5850814571223308
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.32089410817828923
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04507439421022819
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-15
  object:
    shape: octagonal_prism
    mass: 0.18553237332884853
    friction: 1.2943669773917823
  sensor_noise: 1.5078309606681897
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.44621115666030364
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06708414582768193
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-16
  object:
    shape: octagonal_prism
    mass: 0.259877487346868
    friction: 1.457553004221827
  sensor_noise: 0.925712420246895
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.12589360713900796
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06526267065647681
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-17
  object:
    shape: octagonal_prism
    mass: 0.08216730502229667
    friction: 0.6231560577095016
  sensor_noise: 1.8686493143447205
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1668682095792013
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09832806684566268
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-18
  object:
    shape: octagonal_prism
    mass: 0.1522674077270545
    friction: 1.0953207380037382
  sensor_noise: 0.5278777951972444
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.12489693093280577
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.02889853723467014
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-19
  object:
    shape: octagonal_prism
    mass: 0.3534085869630554
    friction: 0.7199912274012258
  sensor_noise: 1.1825392947325435
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3281647639452445
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04658534843618194
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-20
  object:
    shape: octagonal_prism
    mass: 0.499862324129197
    friction: 1.2952825700823016
  sensor_noise: 1.1419111543104747
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3143030615360871
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06353794873960858
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-21
  object:
    shape: octagonal_prism
    mass: 0.48492501170765895
    friction: 0.8155188302460779
  sensor_noise: 1.4321746355133218
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3341963525444687
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.053553959492433675
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-22
  object:
    shape: octagonal_prism
    mass: 0.14315447224693484
    friction: 1.2053222829093966
  sensor_noise: 1.5800638426309823
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.38899104114178706
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06530757227352095
  label: joint_grasp
  faults: []
- name: octagonal_prism-joint_grasp-23
  object:
    shape: octagonal_prism
    mass: 0.0661564082157885
    friction: 0.6483070539640196
  sensor_noise: 1.6176387406643706
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.22598923188546682
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04125993655347458
  label: joint_grasp
  faults: []
- name: octagonal_prism-twist-0
  object:
    shape: octagonal_prism
    mass: 0.3436654812701266
    friction: 0.9151373985824299
  sensor_noise: 0.9589536742252527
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
    magnitude: 0.03385295772485442
    onset: 0.5
    duration: 1.1955177998293838
    rise: 0.46061209768902084
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-1
  object:
    shape: octagonal_prism
    mass: 0.12922501762616645
    friction: 1.0659661187955913
  sensor_noise: 0.6957289404766258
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
    magnitude: 0.03982430281370296
    onset: 0.5
    duration: 1.7409921978978857
    rise: 0.5699253540437044
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-2
  object:
    shape: octagonal_prism
    mass: 0.34335202405458143
    friction: 0.827869011747251
  sensor_noise: 0.8839294117977887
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
    magnitude: 0.030948746153141922
    onset: 0.5
    duration: 1.4429173672735203
    rise: 0.4358742440613996
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-3
  object:
    shape: octagonal_prism
    mass: 0.2797087715479337
    friction: 1.3036935642463137
  sensor_noise: 1.0117027077886283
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
    magnitude: 0.012490319264359163
    onset: 0.5
    duration: 1.3953067338853073
    rise: 0.5311445318131787
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-4
  object:
    shape: octagonal_prism
    mass: 0.07983268270325053
    friction: 1.1251909923507133
  sensor_noise: 0.8273002391415721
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
    magnitude: 0.016080567635657555
    onset: 0.5
    duration: 1.331273362626158
    rise: 0.35356768137087596
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-5
  object:
    shape: octagonal_prism
    mass: 0.05009095301347453
    friction: 0.7343360069839714
  sensor_noise: 0.6417755128010022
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
    magnitude: 0.021076473757183238
    onset: 0.5
    duration: 1.3133191949122154
    rise: 0.4863332334835311
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-6
  object:
    shape: octagonal_prism
    mass: 0.14570913392711832
    friction: 1.4309422816893638
  sensor_noise: 1.793969489195595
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
    magnitude: 0.015875546353277425
    onset: 0.5
    duration: 1.3757411613661255
    rise: 0.48556151351514126
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-7
  object:
    shape: octagonal_prism
    mass: 0.3219533630430797
    friction: 0.669476810183789
  sensor_noise: 0.6534725257326435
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
    magnitude: 0.01795671532368844
    onset: 0.5
    duration: 1.0033338627925659
    rise: 0.20917127068479344
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-8
  object:
    shape: octagonal_prism
    mass: 0.41889670083603026
    friction: 0.5713376557983805
  sensor_noise: 1.7801731181034204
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
    magnitude: 0.0149667916893437
    onset: 0.5
    duration: 0.9984692373798759
    rise: 0.3770799156019994
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-9
  object:
    shape: octagonal_prism
    mass: 0.458505647343601
    friction: 1.4066086158012112
  sensor_noise: 1.965391049288024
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
    magnitude: 0.016836946944218893
    onset: 0.5
    duration: 1.144533132013779
    rise: 0.506289426228361
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-10
  object:
    shape: octagonal_prism
    mass: 0.306404116672221
    friction: 1.3893289905115949
  sensor_noise: 1.839564589500743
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
    magnitude: 0.010586011136126809
    onset: 0.5
    duration: 1.4741744145395852
    rise: 0.36257461972638755
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-11
  object:
    shape: octagonal_prism
    mass: 0.15607393554987742
    friction: 0.5931894766388566
  sensor_noise: 1.303065944575166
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
    magnitude: 0.03498851937025714
    onset: 0.5
    duration: 1.1864754903856254
    rise: 0.2957954308019813
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-12
  object:
    shape: octagonal_prism
    mass: 0.35547809329253144
    friction: 1.2305994859814158
  sensor_noise: 0.7535107449457535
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
    magnitude: 0.031237054859658095
    onset: 0.5
    duration: 1.6070906119019757
    rise: 0.4647766021385829
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-13
  object:
    shape: octagonal_prism
    mass: 0.38031591940723536
    friction: 0.6453382322644236
  sensor_noise: 0.5377055084718942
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
    magnitude: 0.024151468607222476
    onset: 0.5
    duration: 1.3610199005999506
    rise: 0.41463881970879285
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-14
  object:
    shape: octagonal_prism
    mass: 0.3120749487212752
    friction: 0.9086277312234737
  sensor_noise: 0.903848019898521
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
    magnitude: 0.015025554824351325
    onset: 0.5
    duration: 1.0272565811330467
    rise: 0.21117183295704148
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-15
  object:
    shape: octagonal_prism
    mass: 0.37093611343897653
    friction: 0.5841500918305111
  sensor_noise: 1.1697894175841512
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
    magnitude: 0.03425539918520012
    onset: 0.5
    duration: 1.366527043920229
    rise: 0.41012149136960846
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-16
  object:
    shape: octagonal_prism
    mass: 0.2596738451614146
    friction: 1.0660668365916277
  sensor_noise: 0.8363749407248284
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
    magnitude: 0.03173720585813382
    onset: 0.5
    duration: 1.4701208910463863
    rise: 0.40364331912025153
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-17
  object:
    shape: octagonal_prism
    mass: 0.45194993814799056
    friction: 1.448693018368774
  sensor_noise: 1.314983962411763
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
    magnitude: 0.022149288087642084
    onset: 0.5
    duration: 1.2402971078662262
    rise: 0.32685331202584883
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-18
  object:
    shape: octagonal_prism
    mass: 0.37189190090985447
    friction: 0.9730265511880545
  sensor_noise: 1.979486676460594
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
    magnitude: 0.0284672710145601
    onset: 0.5
    duration: 1.0750175876432042
    rise: 0.45303309039869755
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-19
  object:
    shape: octagonal_prism
    mass: 0.44460051515837284
    friction: 0.8895800939298781
  sensor_noise: 0.5590235802337571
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
    magnitude: 0.019802142396718507
    onset: 0.5
    duration: 0.8958374656809436
    rise: 0.21446576397132497
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-20
  object:
    shape: octagonal_prism
    mass: 0.4991680699187498
    friction: 0.67676308863326
  sensor_noise: 0.994968768770663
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
    magnitude: 0.03172808877705335
    onset: 0.5
    duration: 1.1121903011128573
    rise: 0.2824624616135053
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-21
  object:
    shape: octagonal_prism
    mass: 0.44996853994353414
    friction: 1.1120337318998028
  sensor_noise: 1.1030440281509766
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
    magnitude: 0.01142148896106125
    onset: 0.5
    duration: 1.078043886126446
    rise: 0.39215236589148994
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-22
  object:
    shape: octagonal_prism
    mass: 0.45371449687521753
    friction: 1.4536271635350868
  sensor_noise: 0.8937169492086554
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
    magnitude: 0.03287280869673514
    onset: 0.5
    duration: 1.163552739517446
    rise: 0.24272807677371988
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-twist-23
  object:
    shape: octagonal_prism
    mass: 0.1832925074259671
    friction: 1.1853310779264483
  sensor_noise: 1.3670904107925708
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
    magnitude: 0.03462817830890365
    onset: 0.5
    duration: 1.2989887228844892
    rise: 0.4184867634724937
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: octagonal_prism-bump-0
  object:
    shape: octagonal_prism
    mass: 0.4994213270244108
    friction: 1.300858670910344
  sensor_noise: 1.830975724828654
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
    magnitude: 8.522762973328154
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
    mass: 0.18525053069318093
    friction: 0.7896373455071817
  sensor_noise: 1.0175687390622694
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
    magnitude: 5.291225830527791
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
    mass: 0.46392130110058527
    friction: 1.4380091492828693
  sensor_noise: 0.6706396093272715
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
    magnitude: 4.831467553859657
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
    mass: 0.39198969440490444
    friction: 0.6158722933289943
  sensor_noise: 0.6438170149771703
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
    magnitude: 4.112519771881967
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
    mass: 0.38379407468052607
    friction: 1.4668530035267997
  sensor_noise: 1.686272908644499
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
    magnitude: 9.966263233279172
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
    mass: 0.25271560496569934
    friction: 0.9470016764273511
  sensor_noise: 1.532958301281936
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
    magnitude: 5.975143441681325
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
    mass: 0.19631177425239965
    friction: 0.9334696496619097
  sensor_noise: 1.760012549894908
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
    magnitude: 7.968828194988214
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
    mass: 0.09049276481084104
    friction: 1.1206144410422407
  sensor_noise: 1.1207397394453595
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
    magnitude: 5.438078658488429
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
    mass: 0.07724638332062789
    friction: 0.8000054708676458
  sensor_noise: 0.5820918001060935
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
    magnitude: 5.315354500279934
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
    mass: 0.4895916617420979
    friction: 0.8879213606563572
  sensor_noise: 0.8458746525382267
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
    magnitude: 3.25178868105405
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
    mass: 0.11604500836880133
    friction: 1.1501523078205211
  sensor_noise: 1.2274384755012921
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
    magnitude: 8.532291449142111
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
    mass: 0.42014057020424195
    friction: 0.5666174464737121
  sensor_noise: 1.3563415680309134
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
    magnitude: 7.58368397835169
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
    mass: 0.07455503724477672
    friction: 1.2507816821789155
  sensor_noise: 0.8557454470243423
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
    magnitude: 5.728209771889826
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
    mass: 0.4916356264805222
    friction: 1.1884421113190946
  sensor_noise: 0.9717475779298037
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
    magnitude: 3.737892931563343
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
    mass: 0.3053995001839886
    friction: 0.6362005614650387
  sensor_noise: 1.3713616111729718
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
    magnitude: 9.80613717923194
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
    mass: 0.3081453325634545
    friction: 0.6871681432621578
  sensor_noise: 1.4575702400639052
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
    magnitude: 5.237731359690018
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-16
  object:
    shape: octagonal_prism
    mass: 0.28606123822007196
    friction: 0.5357217948282278
  sensor_noise: 1.8158473667891903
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
    magnitude: 8.3317043916817
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-17
  object:
    shape: octagonal_prism
    mass: 0.3491791058455161
    friction: 0.6136529144016624
  sensor_noise: 1.4329362943883415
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
    magnitude: 4.03700103249388
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-18
  object:
    shape: octagonal_prism
    mass: 0.33259409314195054
    friction: 1.1203188341591082
  sensor_noise: 1.8035057518886681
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
    magnitude: 5.253607191573511
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-19
  object:
    shape: octagonal_prism
    mass: 0.4173376535343415
    friction: 0.7242619042951394
  sensor_noise: 0.9318551147442052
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
    magnitude: 5.743672713784306
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-20
  object:
    shape: octagonal_prism
    mass: 0.10085754773031005
    friction: 0.7018502671870037
  sensor_noise: 0.5912133380116581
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
    magnitude: 9.351773053796883
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-21
  object:
    shape: octagonal_prism
    mass: 0.48078720952999415
    friction: 1.4286286104931476
  sensor_noise: 1.7031507696451955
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
    magnitude: 6.009089128906693
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-22
  object:
    shape: octagonal_prism
    mass: 0.3904958675013675
    friction: 0.8450832436889015
  sensor_noise: 0.7854401232124261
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
    magnitude: 6.411115127422951
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: octagonal_prism-bump-23
  object:
    shape: octagonal_prism
    mass: 0.14293852150045397
    friction: 1.2794526494910494
  sensor_noise: 0.5835516087689202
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
    magnitude: 9.534376407097394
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
    mass: 0.36459856324715145
    friction: 1.4049417118572816
  sensor_noise: 1.4744310040324866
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
    magnitude: 4.7404849489871985
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 4.680969053384816
    tremor: 0.059195712286075466
    rate: 9.707882454419792
  label: back
  faults: []
- name: octagonal_prism-insist-1
  object:
    shape: octagonal_prism
    mass: 0.4721240549701069
    friction: 1.0346083702201847
  sensor_noise: 1.4304756951431576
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
    magnitude: 6.47931474861175
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 11.130888471401981
    tremor: 0.06479646503746232
    rate: 8.183275991974693
  label: back
  faults: []
- name: octagonal_prism-insist-2
  object:
    shape: octagonal_prism
    mass: 0.4609879992052366
    friction: 1.1262888532453508
  sensor_noise: 1.0632989091487306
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
    magnitude: 5.616949621386643
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 11.061203340434503
    tremor: 0.07867195482115932
    rate: 6.207942312359181
  label: back
  faults: []
- name: octagonal_prism-insist-3
  object:
    shape: octagonal_prism
    mass: 0.2336508172616683
    friction: 0.9013556606521109
  sensor_noise: 1.42105114936694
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
    magnitude: 4.832196335298326
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 13.911244699894558
    tremor: 0.035085898882518333
    rate: 6.798449370680279
  label: back
  faults: []
- name: octagonal_prism-insist-4
  object:
    shape: octagonal_prism
    mass: 0.2314484790461756
    friction: 0.9248141023838861
  sensor_noise: 1.158854365292696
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
    magnitude: 5.769159071360923
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 9.799400472719226
    tremor: 0.0502545078245975
    rate: 2.449736436325133
  label: back
  faults: []
- name: octagonal_prism-insist-5
  object:
    shape: octagonal_prism
    mass: 0.24180395302794222
    friction: 0.9673648506708695
  sensor_noise: 1.6407906543218433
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
    magnitude: 4.150020284792071
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 14.086887533393641
    tremor: 0.036604447243172154
    rate: 5.7200628187627425
  label: back
  faults: []
- name: octagonal_prism-insist-6
  object:
    shape: octagonal_prism
    mass: 0.1966853505172369
    friction: 1.34216357618307
  sensor_noise: 1.9645935034450013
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
    magnitude: 7.707931946590641
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 14.714048575585362
    tremor: 0.03544778251060799
    rate: 9.067067471479502
  label: back
  faults: []
- name: octagonal_prism-insist-7
  object:
    shape: octagonal_prism
    mass: 0.15657644484106586
    friction: 0.913767237324125
  sensor_noise: 1.8327142939609844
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
    magnitude: 4.8777007857427375
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 3.5324328903218327
    tremor: 0.03554932597405663
    rate: 6.454440919472966
  label: back
  faults: []
- name: octagonal_prism-insist-8
  object:
    shape: octagonal_prism
    mass: 0.12139133696018584
    friction: 0.8787541401528025
  sensor_noise: 0.6727665417250375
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
    magnitude: 6.69392510305656
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 15.163563875769384
    tremor: 0.07639876421802808
    rate: 4.219665221780924
  label: back
  faults: []
- name: octagonal_prism-insist-9
  object:
    shape: octagonal_prism
    mass: 0.4558903741523686
    friction: 1.4080083348029502
  sensor_noise: 1.4804848906997399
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
    magnitude: 4.060566637428072
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.9392145868881463
    tremor: 0.038976313683222304
    rate: 4.563998805958848
  label: back
  faults: []
- name: octagonal_prism-insist-10
  object:
    shape: octagonal_prism
    mass: 0.2909526962869675
    friction: 1.0398388885573349
  sensor_noise: 1.9399931721593355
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
    magnitude: 7.700327904511608
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.179534925884427
    tremor: 0.058318109744230025
    rate: 5.487319277848115
  label: back
  faults: []
- name: octagonal_prism-insist-11
  object:
    shape: octagonal_prism
    mass: 0.4075538530338186
    friction: 0.5912982439991391
  sensor_noise: 0.7152376155594962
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
    magnitude: 5.034860572220461
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 9.674949234533894
    tremor: 0.014191645395270661
    rate: 9.579446852704669
  label: back
  faults: []
- name: octagonal_prism-insist-12
  object:
    shape: octagonal_prism
    mass: 0.28926342400274696
    friction: 0.5992645398909167
  sensor_noise: 1.3270083032964002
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
    magnitude: 7.483284584155297
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 4.164656788374068
    tremor: 0.030351559888942524
    rate: 7.687737273350351
  label: back
  faults: []
- name: octagonal_prism-insist-13
  object:
    shape: octagonal_prism
    mass: 0.11641472139677327
    friction: 1.0461015368598785
  sensor_noise: 1.8943324898531861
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
    magnitude: 6.009659321952588
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 15.094265547661232
    tremor: 0.055839499766605884
    rate: 8.707651027693672
  label: back
  faults: []
- name: octagonal_prism-insist-14
  object:
    shape: octagonal_prism
    mass: 0.1459997174452219
    friction: 0.7700522577623533
  sensor_noise: 1.4282288762828619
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
    magnitude: 5.124117179350231
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 12.525814840102253
    tremor: 0.06145702362341523
    rate: 3.30687339661701
  label: back
  faults: []
- name: octagonal_prism-insist-15
  object:
    shape: octagonal_prism
    mass: 0.4207885533619328
    friction: 1.411645745991057
  sensor_noise: 0.9052922130157656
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
    magnitude: 7.449497447026241
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 1.084675287991801
    tremor: 0.03679246802694538
    rate: 9.904043798258567
  label: back
  faults: []
- name: octagonal_prism-insist-16
  object:
    shape: octagonal_prism
    mass: 0.17256151621551735
    friction: 0.9631753297870801
  sensor_noise: 1.13953574099174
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
    magnitude: 7.3187033230445415
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 3.4425738807532746
    tremor: 0.004931955561636343
    rate: 3.9652987695058286
  label: back
  faults: []
- name: octagonal_prism-insist-17
  object:
    shape: octagonal_prism
    mass: 0.12272180991023607
    friction: 1.2430260811605809
  sensor_noise: 0.8991755070284935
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
    magnitude: 6.6241313777512705
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 12.383965228365597
    tremor: 0.044591776726766286
    rate: 9.224450741263643
  label: back
  faults: []
- name: octagonal_prism-insist-18
  object:
    shape: octagonal_prism
    mass: 0.4703759630765149
    friction: 0.9915534112768118
  sensor_noise: 1.4049913630034134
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
    magnitude: 5.045238840599618
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 12.169329935269753
    tremor: 0.07341993497374097
    rate: 3.6182677981955313
  label: back
  faults: []
- name: octagonal_prism-insist-19
  object:
    shape: octagonal_prism
    mass: 0.40816472596881187
    friction: 0.7952288313420075
  sensor_noise: 0.9176970643151836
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
    magnitude: 4.216125956261809
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 10.40891849548866
    tremor: 0.01479080441984686
    rate: 2.4659373243293876
  label: back
  faults: []
- name: octagonal_prism-insist-20
  object:
    shape: octagonal_prism
    mass: 0.1827078698211082
    friction: 1.4585911361742174
  sensor_noise: 1.5569525639836228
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
    magnitude: 5.000872049181009
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 2.7720244604950506
    tremor: 0.0007978907547996083
    rate: 4.052729425715186
  label: back
  faults: []
- name: octagonal_prism-insist-21
  object:
    shape: octagonal_prism
    mass: 0.2721985024424398
    friction: 1.472544485565177
  sensor_noise: 0.9919741665330333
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
    magnitude: 5.777561460634782
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 17.849862401109714
    tremor: 0.006950031187156336
    rate: 3.768981782972272
  label: back
  faults: []
- name: octagonal_prism-insist-22
  object:
    shape: octagonal_prism
    mass: 0.26411087584375825
    friction: 1.2576899822663627
  sensor_noise: 1.5901197393513755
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
    magnitude: 4.3479386352744385
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.710939872997931
    tremor: 0.002553091603548694
    rate: 7.256491750996379
  label: back
  faults: []
- name: octagonal_prism-insist-23
  object:
    shape: octagonal_prism
    mass: 0.2116421657361841
    friction: 1.328887244755221
  sensor_noise: 1.3890395868160315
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
    magnitude: 4.719661526223701
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 3.6414398226972233
    tremor: 0.04488924675921379
    rate: 7.502304841565089
  label: back
  faults: []
- name: octagonal_prism-approach-0
  object:
    shape: octagonal_prism
    mass: 0.19208688272044916
    friction: 0.7934936749750788
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9407056115953265
    displacement:
    - -0.3827258892934674
    - -0.21353031661208124
    - -0.15979437021706144
    turn_deg:
    - -11.846636750015758
    - 5.2144226427132745
    - -51.14339890269369
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.7179769198746768
    duration: 1.8436915466072221
    rise: 0.6698448199755778
    off_axis_deg: 19.206636385266066
    tremor: 0.06785791508086787
  label: approach
  faults: []
- name: octagonal_prism-approach-1
  object:
    shape: octagonal_prism
    mass: 0.47215689576763986
    friction: 1.3033127992667106
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0400009563955221
    displacement:
    - 0.13690829913555963
    - 0.27665277814481515
    - 0.25662753074482614
    turn_deg:
    - -23.93262566637839
    - 3.3251533288325037
    - -17.76475596104865
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.806551959772734
    duration: 1.9204891879644324
    rise: 0.6516394392557728
    off_axis_deg: 18.056656165313164
    tremor: 0.06337572766899724
  label: approach
  faults: []
- name: octagonal_prism-approach-2
  object:
    shape: octagonal_prism
    mass: 0.3462428021795592
    friction: 1.2977135046832253
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9368090021720865
    displacement:
    - 0.15255709673569795
    - 0.05178004591251954
    - -0.4110492684584398
    turn_deg:
    - 8.674780759899292
    - -17.07217842802826
    - -42.98349075068599
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0468619633878533
    onset: 2.404452844546844
    duration: 1.437893180037352
    rise: 0.45722210397056184
    off_axis_deg: 13.57830880996424
    tremor: 0.06498003975002155
  label: approach
  faults: []
- name: octagonal_prism-approach-3
  object:
    shape: octagonal_prism
    mass: 0.4148121229712227
    friction: 1.0690188647452934
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8595544926232029
    displacement:
    - 0.39776207737362285
    - 0.22428149270772701
    - -0.2125867376261687
    turn_deg:
    - 12.461959083898373
    - 9.010127081311401
    - 47.807997202048966
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.850885214486059
    onset: 1.428014569847081
    duration: 1.7695690228923464
    rise: 0.7672138291625694
    off_axis_deg: 1.9465085058513854
    tremor: 0.07931672818805209
  label: approach
  faults: []
- name: octagonal_prism-approach-4
  object:
    shape: octagonal_prism
    mass: 0.31807969547663095
    friction: 1.4028982620016062
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0212529293002166
    displacement:
    - -0.06438831429085093
    - 0.07805843308125404
    - 0.5338065763084059
    turn_deg:
    - -23.377861752727444
    - 0.17540597987845585
    - 1.9130630818263086
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.925261620171103
    onset: 1.862678019738245
    duration: 1.3354976547532398
    rise: 0.22873485829092965
    off_axis_deg: 2.183586962999138
    tremor: 0.004582495392502386
  label: approach
  faults: []
- name: octagonal_prism-approach-5
  object:
    shape: octagonal_prism
    mass: 0.4412952170311541
    friction: 0.6065198878225012
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9209205392107751
    displacement:
    - -0.13907687432844887
    - 0.3767323714494366
    - 0.28584104812295485
    turn_deg:
    - -0.13102887084120007
    - -0.08510463397798125
    - -37.046543436567795
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.131714795909775
    duration: 1.7267794569367043
    rise: 0.5392228133489652
    off_axis_deg: 14.877969893825638
    tremor: 0.04432929567269746
  label: approach
  faults: []
- name: octagonal_prism-approach-6
  object:
    shape: octagonal_prism
    mass: 0.26609814180569186
    friction: 1.0135299708779386
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7318288825113318
    displacement:
    - -0.09080694703065952
    - 0.15044985540408126
    - -0.1993089472920919
    turn_deg:
    - -4.908946115945078
    - 21.79099008133919
    - -8.81890965900024
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.1158896657200046
    duration: 2.095182606229142
    rise: 0.7865483773107278
    off_axis_deg: 3.4464481542045733
    tremor: 0.046577172371887465
  label: approach
  faults: []
- name: octagonal_prism-approach-7
  object:
    shape: octagonal_prism
    mass: 0.3210970516834009
    friction: 1.3810252716622047
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7237979859868926
    displacement:
    - -0.18946076882890667
    - -0.10085386027537108
    - 0.10325897536347098
    turn_deg:
    - -1.9518221000895437
    - -1.5299211488456987
    - 60.178208292105495
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.0473060533555514
    duration: 1.9322893316659449
    rise: 0.4396877389257573
    off_axis_deg: 16.000950890272158
    tremor: 0.07925224484948477
  label: approach
  faults: []
- name: octagonal_prism-approach-8
  object:
    shape: octagonal_prism
    mass: 0.07483687793245868
    friction: 0.6982229254108308
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1169706167104554
    displacement:
    - 0.0798724727658691
    - 0.4717930638346437
    - -0.08075110027338588
    turn_deg:
    - 0.7508672529331607
    - 1.9521924800493777
    - 22.437310849906922
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.865435521320984
    onset: 2.363402265838054
    duration: 1.6437858092684112
    rise: 0.44232209966661246
    off_axis_deg: 3.096309804455055
    tremor: 0.05260538121873718
  label: approach
  faults: []
- name: octagonal_prism-approach-9
  object:
    shape: octagonal_prism
    mass: 0.06892587360372444
    friction: 0.9724036838371399
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9217459737204092
    displacement:
    - -0.03973966757717081
    - 0.34949592876006796
    - -0.07942493716841008
    turn_deg:
    - -6.0978962486504455
    - 12.259525733215662
    - 18.787734044346664
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.6675377778635425
    duration: 1.5568518205291844
    rise: 0.6536155865069991
    off_axis_deg: 0.9005199517164697
    tremor: 0.07036068248384955
  label: approach
  faults: []
- name: octagonal_prism-approach-10
  object:
    shape: octagonal_prism
    mass: 0.3363615359378722
    friction: 0.5225554430445223
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0073263380940995
    displacement:
    - 0.18313268516022838
    - 0.31523133944939685
    - 0.3605290328827574
    turn_deg:
    - 0.3010709419926232
    - -6.637902038338659
    - 51.04816873870715
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.9248149764412754
    duration: 1.4199277922467064
    rise: 0.5795743488356024
    off_axis_deg: 7.8916488778133225
    tremor: 0.07654464153561073
  label: approach
  faults: []
- name: octagonal_prism-approach-11
  object:
    shape: octagonal_prism
    mass: 0.07798202362570336
    friction: 1.0787906792307327
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0510795959005168
    displacement:
    - 0.17493069397681404
    - 0.1974685278055404
    - -0.5101544166563715
    turn_deg:
    - 10.65219744269398
    - -18.132234588303795
    - 57.86607808669871
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.17695244004959
    onset: 1.6651325026053163
    duration: 1.8041819203210228
    rise: 0.6230411647519087
    off_axis_deg: 6.541748867090398
    tremor: 0.013285655857871692
  label: approach
  faults: []
- name: octagonal_prism-approach-12
  object:
    shape: octagonal_prism
    mass: 0.4852572419436983
    friction: 0.7567341397436692
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.760895747855388
    displacement:
    - -0.06648974826255183
    - -0.33132675081358115
    - -0.19920773971853456
    turn_deg:
    - 7.951838393024871
    - 16.444188529095936
    - -27.307800786879767
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.1128414074603694
    onset: 1.9629992665260398
    duration: 1.6465566246162355
    rise: 0.5474578756740868
    off_axis_deg: 17.38931806489137
    tremor: 0.0029252720720903814
  label: approach
  faults: []
- name: octagonal_prism-approach-13
  object:
    shape: octagonal_prism
    mass: 0.13602455050053663
    friction: 1.105376509754964
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.201795023471143
    displacement:
    - -0.4753453191728472
    - -0.2164446699746086
    - -0.0896337753003022
    turn_deg:
    - 16.84761042721059
    - -8.122697112849044
    - -27.664663093589056
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.754072594902708
    onset: 2.288626412559654
    duration: 1.981375160073998
    rise: 0.5594211507523457
    off_axis_deg: 2.059121660858909
    tremor: 0.03984190102251582
  label: approach
  faults: []
- name: octagonal_prism-approach-14
  object:
    shape: octagonal_prism
    mass: 0.15083992189944478
    friction: 1.0125372693623023
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9044409235281228
    displacement:
    - 0.19214226733528553
    - 0.25172596750630144
    - 0.02938489490338441
    turn_deg:
    - 2.811486280452235
    - -6.860377226137067
    - -88.75705511499845
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.268119991424383
    onset: 2.256924918156523
    duration: 1.3228658503007882
    rise: 0.31315846799116237
    off_axis_deg: 17.855748104140815
    tremor: 0.01188709330163566
  label: approach
  faults: []
- name: octagonal_prism-approach-15
  object:
    shape: octagonal_prism
    mass: 0.24110366417951967
    friction: 1.3679036935117712
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8271794308360357
    displacement:
    - -0.021026325954460093
    - -0.31150551569131724
    - -0.18315259810212797
    turn_deg:
    - 19.01740786530655
    - -21.560241442637754
    - 4.114450499735028
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.9409170557391184
    duration: 1.8855501953174545
    rise: 0.774146027583182
    off_axis_deg: 2.2970137115647637
    tremor: 0.016409260409285
  label: approach
  faults: []
- name: octagonal_prism-approach-16
  object:
    shape: octagonal_prism
    mass: 0.18088380865998255
    friction: 1.3164037316639745
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7835901996764839
    displacement:
    - -0.1730198927222371
    - 0.19328359409704426
    - 0.2186642515636415
    turn_deg:
    - -3.447717749823195
    - -1.997175116775549
    - 9.072287347829871
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.487226553266426
    onset: 2.225845438350102
    duration: 1.9196160934448931
    rise: 0.4410150469673655
    off_axis_deg: 11.291081826353174
    tremor: 0.07231680668817393
  label: approach
  faults: []
- name: octagonal_prism-approach-17
  object:
    shape: octagonal_prism
    mass: 0.3955772746955176
    friction: 0.719987807814508
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8801460360020545
    displacement:
    - -0.3149823363345173
    - 0.21754256058512625
    - -0.03507722729301756
    turn_deg:
    - 24.159915058690366
    - -17.46179660299853
    - 17.13433593178968
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.595610765531939
    onset: 1.3969599956454584
    duration: 1.4856712540112684
    rise: 0.45330890952738834
    off_axis_deg: 8.031601682679506
    tremor: 0.0739099031163874
  label: approach
  faults: []
- name: octagonal_prism-approach-18
  object:
    shape: octagonal_prism
    mass: 0.06831644810480736
    friction: 1.380740971890496
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2453911839980984
    displacement:
    - 0.1142242238696785
    - -0.389586805045356
    - 0.33421203190532156
    turn_deg:
    - -7.391154349507509
    - -11.992878877330316
    - 56.269158022388154
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.48624607555081
    onset: 1.9915416176768028
    duration: 2.1118670192286686
    rise: 0.7005682292273936
    off_axis_deg: 13.674575052497513
    tremor: 0.07407158237028656
  label: approach
  faults: []
- name: octagonal_prism-approach-19
  object:
    shape: octagonal_prism
    mass: 0.42446385523601576
    friction: 1.1408290826432936
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7626544227545293
    displacement:
    - 0.18782865061354864
    - 0.047564645367432115
    - 0.11519979770267862
    turn_deg:
    - -18.799255294277717
    - -2.857707543683307
    - 8.572797937337242
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.7603712024326668
    duration: 2.2301656087157733
    rise: 0.7817570782915
    off_axis_deg: 1.0638399579155045
    tremor: 0.04932441242045303
  label: approach
  faults: []
- name: octagonal_prism-approach-20
  object:
    shape: octagonal_prism
    mass: 0.13122582972881397
    friction: 1.0956428722638218
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.6853436559776369
    displacement:
    - 0.0481920640259899
    - 0.3041667791870073
    - 0.00899878504116587
    turn_deg:
    - 5.075161677575147
    - -3.8636312670561326
    - -36.25414572925898
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.903474408468226
    onset: 1.905927514001452
    duration: 1.7209052471076889
    rise: 0.28274964939793645
    off_axis_deg: 14.26905074689971
    tremor: 0.008061979813315974
  label: approach
  faults: []
- name: octagonal_prism-approach-21
  object:
    shape: octagonal_prism
    mass: 0.1207393795065983
    friction: 0.7686300314341946
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7061329733671587
    displacement:
    - -0.03367508548026658
    - 0.2216190396716131
    - -0.04855381652088222
    turn_deg:
    - 9.53870476923356
    - 4.00303782731582
    - 63.00295864515036
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0884421252167553
    onset: 1.2150987117756258
    duration: 2.020159902889223
    rise: 0.6211617264691564
    off_axis_deg: 9.575367545949016
    tremor: 0.035908029198735945
  label: approach
  faults: []
- name: octagonal_prism-approach-22
  object:
    shape: octagonal_prism
    mass: 0.21408491939355628
    friction: 1.3014626419927826
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9688670832784049
    displacement:
    - 0.3088148906346282
    - 0.1296975636177728
    - 0.21362613874770284
    turn_deg:
    - 13.649825284279755
    - 7.7680999780342335
    - -16.311654163592934
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.2541416415168603
    duration: 1.5144137268876534
    rise: 0.43867522878514675
    off_axis_deg: 10.010864409287404
    tremor: 0.024746061450951914
  label: approach
  faults: []
- name: octagonal_prism-approach-23
  object:
    shape: octagonal_prism
    mass: 0.24204462981375574
    friction: 1.385115513057014
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.824477953579468
    displacement:
    - -0.25803015056867246
    - -0.06669738996132035
    - -0.1476249967437271
    turn_deg:
    - -4.2958337280030525
    - 28.66116393408097
    - 51.747495491100494
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.998745765818773
    onset: 1.3632707449675743
    duration: 1.2704401241340957
    rise: 0.2409376906727027
    off_axis_deg: 1.9503871439343734
    tremor: 0.011980604544322348
  label: approach
  faults: []
- name: octagonal_prism-sequence-front-up
  object:
    shape: octagonal_prism
    mass: 0.34033707205050306
    friction: 1.138323042819803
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
    magnitude: 2.681984371789008
    onset: 0.5
    duration: 1.796319311725031
    rise: 0.46838732182082593
    off_axis_deg: 9.746276248894485
    tremor: 0.01817081380135357
  - kind: pull
    direction: up
    magnitude: 4.704163254469947
    onset: 3.096319311725031
    duration: 2.082921688890107
    rise: 0.6066937201789551
    off_axis_deg: 9.258424620031375
    tremor: 0.07311043714210513
  - kind: pull
    direction: back
    magnitude: 3.1783148559025016
    onset: 5.979241000615137
    duration: 1.6792920121875006
    rise: 0.512169706416892
    off_axis_deg: 1.8310598767531405
    tremor: 0.03110763808319914
  label: sequence
  faults: []
- name: octagonal_prism-sequence-front-down
  object:
    shape: octagonal_prism
    mass: 0.46382819038923745
    friction: 1.3968076613177067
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
    magnitude: 4.714948957677903
    onset: 0.5
    duration: 2.1483398514416505
    rise: 0.6740029442426507
    off_axis_deg: 14.100044017637002
    tremor: 0.011605918307116516
  - kind: pull
    direction: down
    magnitude: 4.240197460369792
    onset: 3.4483398514416503
    duration: 1.5994684198671898
    rise: 0.33572174832581686
    off_axis_deg: 17.037077463119083
    tremor: 0.0579071499131216
  - kind: pull
    direction: back
    magnitude: 2.850179344642968
    onset: 5.84780827130884
    duration: 1.6455487242870548
    rise: 0.5739193588853018
    off_axis_deg: 0.5492897998472479
    tremor: 0.04644975954600468
  label: sequence
  faults: []
- name: octagonal_prism-sequence-front-twist
  object:
    shape: octagonal_prism
    mass: 0.2824443433399309
    friction: 0.5265658175349145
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
    magnitude: 1.3303568341514436
    onset: 0.5
    duration: 1.5018684748296596
    rise: 0.4198292324288774
    off_axis_deg: 6.289910925840467
    tremor: 0.0005899196645374971
  - kind: torque
    axis: -pitch
    magnitude: 0.034071400192208445
    onset: 2.80186847482966
    duration: 1.71960880119932
    rise: 0.5600641424370323
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.77620160269432
    onset: 5.32147727602898
    duration: 1.9995189402321645
    rise: 0.6760461906788322
    off_axis_deg: 0.05377679904968957
    tremor: 0.06012366804255932
  label: sequence
  faults: []
- name: octagonal_prism-sequence-front-bump
  object:
    shape: octagonal_prism
    mass: 0.4700958608625256
    friction: 1.3754608472369048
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
    magnitude: 1.320743501968073
    onset: 0.5
    duration: 1.6301876415415408
    rise: 0.2605478914601991
    off_axis_deg: 6.552540416900358
    tremor: 0.01936234802575262
  - kind: impulse
    direction: front
    magnitude: 4.202438153862952
    onset: 2.930187641541541
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.493605554677158
    onset: 3.750187641541541
    duration: 1.4838919872507104
    rise: 0.6680185662114204
    off_axis_deg: 15.18051916635088
    tremor: 0.05065142446717037
  label: sequence
  faults: []
- name: octagonal_prism-sequence-up-front
  object:
    shape: octagonal_prism
    mass: 0.10871133297453628
    friction: 0.7980390355987622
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
    magnitude: 1.483473376740343
    onset: 0.5
    duration: 2.016099545358908
    rise: 0.5853838414342991
    off_axis_deg: 13.29000780109858
    tremor: 0.02907094301573893
  - kind: pull
    direction: front
    magnitude: 4.785232833857387
    onset: 3.3160995453589077
    duration: 1.544960788940528
    rise: 0.24659919927648427
    off_axis_deg: 6.667882244035692
    tremor: 0.020055174594417916
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.661060334299435
    duration: 1.6553532110890203
    rise: 0.7067198291031433
    off_axis_deg: 6.8433032942197825
    tremor: 0.062232183597872144
  label: sequence
  faults: []
- name: octagonal_prism-sequence-up-down
  object:
    shape: octagonal_prism
    mass: 0.2966917891136943
    friction: 0.7408988744961233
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
    magnitude: 4.412017460434869
    onset: 0.5
    duration: 1.7834964977055132
    rise: 0.38059851474725936
    off_axis_deg: 4.499249818369062
    tremor: 0.02926840529047244
  - kind: pull
    direction: down
    magnitude: 4.841100266240832
    onset: 3.0834964977055135
    duration: 1.5479139853607915
    rise: 0.6652140523614385
    off_axis_deg: 19.958680253811334
    tremor: 0.06214475231652823
  - kind: pull
    direction: back
    magnitude: 3.8576106094674487
    onset: 5.431410483066305
    duration: 1.640858360613755
    rise: 0.48433543144101104
    off_axis_deg: 4.496037461291261
    tremor: 0.0653655781904171
  label: sequence
  faults: []
- name: octagonal_prism-sequence-up-twist
  object:
    shape: octagonal_prism
    mass: 0.18455350798920966
    friction: 0.5734412591521015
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
    magnitude: 3.3216199938768036
    onset: 0.5
    duration: 1.5309066379343048
    rise: 0.3434240399343992
    off_axis_deg: 10.746029139819397
    tremor: 0.0012915048003562292
  - kind: torque
    axis: yaw
    magnitude: 0.01156747116924423
    onset: 2.830906637934305
    duration: 1.3590819771355591
    rise: 0.30251986940167064
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.758756475193236
    onset: 4.989988615069864
    duration: 1.3521747953638896
    rise: 0.43568393323482835
    off_axis_deg: 10.048872490248026
    tremor: 0.055061357777541224
  label: sequence
  faults: []
- name: octagonal_prism-sequence-up-bump
  object:
    shape: octagonal_prism
    mass: 0.21311387905591594
    friction: 0.8452007417974139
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
    magnitude: 1.8292626232265747
    onset: 0.5
    duration: 1.7833252003156068
    rise: 0.7236374999532624
    off_axis_deg: 17.560872280781897
    tremor: 0.03882152009812975
  - kind: impulse
    direction: up
    magnitude: 6.86395793483051
    onset: 3.083325200315607
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.15627197120629
    onset: 3.9033252003156074
    duration: 1.5775121827102443
    rise: 0.7345110686793086
    off_axis_deg: 5.553776598834677
    tremor: 0.05384366231872343
  label: sequence
  faults: []
- name: octagonal_prism-sequence-down-front
  object:
    shape: octagonal_prism
    mass: 0.27350801326745666
    friction: 0.5962407443215547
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
    magnitude: 2.2776101563173867
    onset: 0.5
    duration: 1.6794244650893686
    rise: 0.7150403604733109
    off_axis_deg: 17.262341071706196
    tremor: 0.020628969843558113
  - kind: pull
    direction: front
    magnitude: 2.3065559222819876
    onset: 2.9794244650893686
    duration: 1.9489966506393868
    rise: 0.7460497020911323
    off_axis_deg: 14.945772870452048
    tremor: 0.02048598392828198
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.7284211157287555
    duration: 1.7359429439784773
    rise: 0.7777348607553172
    off_axis_deg: 10.576269813786247
    tremor: 0.0799605930092952
  label: sequence
  faults: []
- name: octagonal_prism-sequence-down-up
  object:
    shape: octagonal_prism
    mass: 0.44811779245432903
    friction: 0.8271806322999515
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
    magnitude: 4.885944831389189
    onset: 0.5
    duration: 1.991306553820039
    rise: 0.6548468147015913
    off_axis_deg: 1.4334927706041567
    tremor: 0.05461205635540673
  - kind: pull
    direction: up
    magnitude: 4.132770700845196
    onset: 3.2913065538200392
    duration: 1.601827002567734
    rise: 0.6788299614615934
    off_axis_deg: 2.7662075077250403
    tremor: 0.0027146168452577245
  - kind: pull
    direction: back
    magnitude: 4.1546742100556635
    onset: 5.693133556387773
    duration: 1.5629974217826552
    rise: 0.5115845310661431
    off_axis_deg: 10.093224601935905
    tremor: 0.04011231522748077
  label: sequence
  faults: []
- name: octagonal_prism-sequence-down-twist
  object:
    shape: octagonal_prism
    mass: 0.4056648595214887
    friction: 0.7879182953752041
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
    magnitude: 2.562735295174186
    onset: 0.5
    duration: 1.7496458148791665
    rise: 0.564674997779074
    off_axis_deg: 19.357183907293116
    tremor: 0.00802045791747636
  - kind: torque
    axis: -pitch
    magnitude: 0.010116738229451952
    onset: 3.0496458148791667
    duration: 1.201728616895123
    rise: 0.46785487241499873
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.059077880287386
    onset: 5.051374431774289
    duration: 2.1668777977312352
    rise: 0.7089861529320467
    off_axis_deg: 13.552730865984152
    tremor: 0.028511404285990354
  label: sequence
  faults: []
- name: octagonal_prism-sequence-down-bump
  object:
    shape: octagonal_prism
    mass: 0.3299842630640736
    friction: 1.4148197487160536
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
    magnitude: 3.0643540129689546
    onset: 0.5
    duration: 1.4622409575514907
    rise: 0.5221624606630211
    off_axis_deg: 10.875623243552106
    tremor: 0.049482354318874835
  - kind: impulse
    direction: down
    magnitude: 5.143401454201916
    onset: 2.762240957551491
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.6807084417587195
    onset: 3.582240957551491
    duration: 1.6645848453380987
    rise: 0.2145272821016282
    off_axis_deg: 10.166573167450451
    tremor: 0.025008720049085137
  label: sequence
  faults: []
- name: octagonal_prism-sequence-twist-front
  object:
    shape: octagonal_prism
    mass: 0.4752550176823508
    friction: 0.7047052054333703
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
    axis: roll
    magnitude: 0.022689795957378193
    onset: 0.5
    duration: 1.6270490166332112
    rise: 0.4603327014411479
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 1.386976176106827
    onset: 2.9270490166332115
    duration: 1.3879140013397708
    rise: 0.40481030833281806
    off_axis_deg: 0.4133557207563121
    tremor: 0.01749346820103242
  - kind: pull
    direction: back
    magnitude: 4.093443416119147
    onset: 5.114963017972982
    duration: 1.5679499044336567
    rise: 0.683343643537411
    off_axis_deg: 19.253662608263948
    tremor: 0.028468646141819515
  label: sequence
  faults: []
- name: octagonal_prism-sequence-twist-up
  object:
    shape: octagonal_prism
    mass: 0.16613821774282173
    friction: 1.3413688839481024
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
    magnitude: 0.034446803140759444
    onset: 0.5
    duration: 1.4316875390211585
    rise: 0.3252797274441316
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 2.7355650676266903
    onset: 2.7316875390211584
    duration: 1.8491108121963666
    rise: 0.4592564224778942
    off_axis_deg: 1.090144587627555
    tremor: 0.01569155940134137
  - kind: pull
    direction: back
    magnitude: 3.6993943799646862
    onset: 5.380798351217525
    duration: 1.847035168377536
    rise: 0.6199037012103621
    off_axis_deg: 19.823248154568084
    tremor: 0.057224670176073876
  label: sequence
  faults: []
- name: octagonal_prism-sequence-twist-down
  object:
    shape: octagonal_prism
    mass: 0.4220834704116669
    friction: 0.7783727286554998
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
    magnitude: 0.012043772297223301
    onset: 0.5
    duration: 1.0960991279480128
    rise: 0.29236919410432016
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 2.3201828640558357
    onset: 2.3960991279480126
    duration: 1.7622486510974822
    rise: 0.48184284936357946
    off_axis_deg: 13.737479177414208
    tremor: 0.014928571027746633
  - kind: pull
    direction: back
    magnitude: 2.482424662033954
    onset: 4.958347779045495
    duration: 1.8963638098141566
    rise: 0.41841625731317544
    off_axis_deg: 10.112574036769953
    tremor: 0.05401913651824252
  label: sequence
  faults: []
- name: octagonal_prism-sequence-twist-bump
  object:
    shape: octagonal_prism
    mass: 0.1501777573586598
    friction: 0.6811965883218508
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
    magnitude: 0.03993824667490285
    onset: 0.5
    duration: 1.2969241878693647
    rise: 0.5640250927584572
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: impulse
    direction: back
    magnitude: 9.048989014029829
    onset: 2.596924187869365
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.401599483118646
    onset: 3.4169241878693652
    duration: 1.3142844769778987
    rise: 0.27684844518552276
    off_axis_deg: 3.3527946271272313
    tremor: 0.05861039607473027
  label: sequence
  faults: []
- name: octagonal_prism-sequence-bump-front
  object:
    shape: octagonal_prism
    mass: 0.14127409762267548
    friction: 1.057027783589699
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
    magnitude: 4.364303457435257
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 1.6574574588810185
    onset: 1.32
    duration: 2.1551426253687094
    rise: 0.7861859753208205
    off_axis_deg: 9.016215149583326
    tremor: 0.0700263714249173
  - kind: pull
    direction: back
    magnitude: 3.2039713534722467
    onset: 4.2751426253687095
    duration: 1.3186683506746033
    rise: 0.4146587536283834
    off_axis_deg: 6.091117657988169
    tremor: 0.02231116179752645
  label: sequence
  faults: []
- name: octagonal_prism-sequence-bump-up
  object:
    shape: octagonal_prism
    mass: 0.272092876094588
    friction: 0.9257987032417668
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
    magnitude: 6.1106284604371535
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 4.005333217073446
    onset: 1.32
    duration: 1.368067736221912
    rise: 0.4472930111368182
    off_axis_deg: 3.5101947160350178
    tremor: 0.012751555466459355
  - kind: pull
    direction: back
    magnitude: 3.3842465728747624
    onset: 3.488067736221912
    duration: 1.595032044743581
    rise: 0.43799720655803387
    off_axis_deg: 7.355416689524732
    tremor: 0.02682099053677595
  label: sequence
  faults: []
- name: octagonal_prism-sequence-bump-down
  object:
    shape: octagonal_prism
    mass: 0.3357247575289318
    friction: 0.6725140714928605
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
    magnitude: 7.02947454196577
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 1.2390524201099447
    onset: 1.32
    duration: 1.2193440033655243
    rise: 0.234367168662864
    off_axis_deg: 19.034008432818347
    tremor: 0.008920625987893472
  - kind: pull
    direction: back
    magnitude: 4.1920550830357435
    onset: 3.3393440033655244
    duration: 1.8100935903282498
    rise: 0.554447524535554
    off_axis_deg: 9.202827748383545
    tremor: 0.04545314531068408
  label: sequence
  faults: []
- name: octagonal_prism-sequence-bump-twist
  object:
    shape: octagonal_prism
    mass: 0.16365214051678387
    friction: 0.9257658177425826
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
    magnitude: 4.698815096160339
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: torque
    axis: -roll
    magnitude: 0.01574033436676868
    onset: 1.32
    duration: 1.394421591391898
    rise: 0.5326172595509
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.5144215913918977
    duration: 2.0021584525048888
    rise: 0.520304046679013
    off_axis_deg: 9.278938976172949
    tremor: 0.05329276671501549
  label: sequence
  faults: []
- name: triangular_prism-back-0
  object:
    shape: triangular_prism
    mass: 0.10050677523823884
    friction: 1.336031922545055
  sensor_noise: 1.4635259078308849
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
    magnitude: 3.9565630186863725
    onset: 0.5
    duration: 2.0013919727929954
    rise: 0.7509657907964271
    off_axis_deg: 14.418888960360452
    tremor: 0.021512833887899294
  label: back
  faults: []
- name: triangular_prism-back-1
  object:
    shape: triangular_prism
    mass: 0.16063636096063905
    friction: 1.4749867089481417
  sensor_noise: 0.5386384650398681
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
    magnitude: 4.529922577291998
    onset: 0.5
    duration: 1.4139521883979702
    rise: 0.2281546355870192
    off_axis_deg: 9.497284081175973
    tremor: 0.0762663473004628
  label: back
  faults: []
- name: triangular_prism-back-2
  object:
    shape: triangular_prism
    mass: 0.4030363266917744
    friction: 1.283381524286911
  sensor_noise: 0.7982453749903046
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
    magnitude: 2.233069271321678
    onset: 0.5
    duration: 1.3319527192084728
    rise: 0.2650967535339874
    off_axis_deg: 12.31813401842163
    tremor: 0.04684539492950045
  label: back
  faults: []
- name: triangular_prism-back-3
  object:
    shape: triangular_prism
    mass: 0.3090139593050551
    friction: 1.4712601888602435
  sensor_noise: 1.2617510467077586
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
    magnitude: 2.6590419658548674
    onset: 0.5
    duration: 1.9924956342712854
    rise: 0.5762591400148753
    off_axis_deg: 8.464430275561213
    tremor: 0.014213971837177129
  label: back
  faults: []
- name: triangular_prism-back-4
  object:
    shape: triangular_prism
    mass: 0.46412137420367466
    friction: 0.9242098696323252
  sensor_noise: 1.4525462282331598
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
    magnitude: 1.8146639465737344
    onset: 0.5
    duration: 1.377300168671753
    rise: 0.30820694695596007
    off_axis_deg: 3.337975664057171
    tremor: 0.03127107109297691
  label: back
  faults: []
- name: triangular_prism-back-5
  object:
    shape: triangular_prism
    mass: 0.15613763575796402
    friction: 1.1081184386835339
  sensor_noise: 1.0035609519413837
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
    magnitude: 4.577682318446711
    onset: 0.5
    duration: 1.8085237345420673
    rise: 0.7749791450250016
    off_axis_deg: 14.539390499217522
    tremor: 0.026084289385606904
  label: back
  faults: []
- name: triangular_prism-back-6
  object:
    shape: triangular_prism
    mass: 0.3461088672851762
    friction: 0.8292924215042506
  sensor_noise: 1.5163952068134279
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
    magnitude: 4.955934644532016
    onset: 0.5
    duration: 1.7875662211490715
    rise: 0.3504173602554328
    off_axis_deg: 16.41580338064156
    tremor: 0.062020455130459604
  label: back
  faults: []
- name: triangular_prism-back-7
  object:
    shape: triangular_prism
    mass: 0.08196070135088546
    friction: 1.160383304123965
  sensor_noise: 1.3326070323358254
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
    magnitude: 3.4440686811073085
    onset: 0.5
    duration: 1.6092224637932768
    rise: 0.5438466927685455
    off_axis_deg: 3.4537949771296006
    tremor: 0.06823777814415478
  label: back
  faults: []
- name: triangular_prism-back-8
  object:
    shape: triangular_prism
    mass: 0.4540256629524343
    friction: 1.1973138564166077
  sensor_noise: 1.968117142042826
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
    magnitude: 2.326490886427209
    onset: 0.5
    duration: 2.094601929953834
    rise: 0.7370817728942973
    off_axis_deg: 10.059529593227268
    tremor: 0.049049238437821094
  label: back
  faults: []
- name: triangular_prism-back-9
  object:
    shape: triangular_prism
    mass: 0.38146096341419
    friction: 0.7699872632364066
  sensor_noise: 0.9982137402250173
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
    magnitude: 1.6045872448482825
    onset: 0.5
    duration: 1.6655774001428574
    rise: 0.5386647565506406
    off_axis_deg: 17.489592259077973
    tremor: 0.06172872345350833
  label: back
  faults: []
- name: triangular_prism-back-10
  object:
    shape: triangular_prism
    mass: 0.41691719433333846
    friction: 0.5840573942887834
  sensor_noise: 1.520022485373365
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
    magnitude: 1.905263658999635
    onset: 0.5
    duration: 1.1220932322453505
    rise: 0.28021167444389083
    off_axis_deg: 4.4771532647503935
    tremor: 0.07112986201964228
  label: back
  faults: []
- name: triangular_prism-back-11
  object:
    shape: triangular_prism
    mass: 0.19729559519969514
    friction: 0.6846999497490147
  sensor_noise: 0.6441732829713511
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
    magnitude: 1.2983810240335747
    onset: 0.5
    duration: 1.5206382231927902
    rise: 0.4749690220196525
    off_axis_deg: 16.204210974712623
    tremor: 0.04181077777446823
  label: back
  faults: []
- name: triangular_prism-back-12
  object:
    shape: triangular_prism
    mass: 0.3768037333113469
    friction: 1.345974591852885
  sensor_noise: 1.6053283311291737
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
    magnitude: 3.8560676497921182
    onset: 0.5
    duration: 2.040320127385817
    rise: 0.657542718655022
    off_axis_deg: 12.079769319935803
    tremor: 0.008291143703610695
  label: back
  faults: []
- name: triangular_prism-back-13
  object:
    shape: triangular_prism
    mass: 0.39953943239622874
    friction: 0.9808211146407299
  sensor_noise: 0.7973788886683337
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
    magnitude: 2.8242572503551826
    onset: 0.5
    duration: 1.3165244601668826
    rise: 0.3002620136897828
    off_axis_deg: 7.113034591104688
    tremor: 0.01338751903950917
  label: back
  faults: []
- name: triangular_prism-back-14
  object:
    shape: triangular_prism
    mass: 0.2194950425370762
    friction: 0.5494781891523608
  sensor_noise: 0.6939978228323622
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
    magnitude: 3.9607140815604414
    onset: 0.5
    duration: 1.5453399432108483
    rise: 0.5036372684546309
    off_axis_deg: 11.411729119377371
    tremor: 0.061763155916706954
  label: back
  faults: []
- name: triangular_prism-back-15
  object:
    shape: triangular_prism
    mass: 0.2233228789599549
    friction: 0.6499058987758856
  sensor_noise: 1.9569353614602218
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
    magnitude: 2.9265652344229314
    onset: 0.5
    duration: 1.5864779568998904
    rise: 0.4336856024786583
    off_axis_deg: 5.33681788333743
    tremor: 0.011981087893770113
  label: back
  faults: []
- name: triangular_prism-back-16
  object:
    shape: triangular_prism
    mass: 0.33421963933252763
    friction: 0.9243275226954435
  sensor_noise: 1.1213192039182647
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
    magnitude: 2.023912430118279
    onset: 0.5
    duration: 1.8222723375164245
    rise: 0.6314089461834841
    off_axis_deg: 7.323513996399409
    tremor: 0.06759310819324696
  label: back
  faults: []
- name: triangular_prism-back-17
  object:
    shape: triangular_prism
    mass: 0.15694363720938248
    friction: 1.4681461944678071
  sensor_noise: 1.0033647936867802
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
    magnitude: 3.984468965604649
    onset: 0.5
    duration: 2.1011865681582975
    rise: 0.7039665151839527
    off_axis_deg: 15.745819211170398
    tremor: 0.014644728203164101
  label: back
  faults: []
- name: triangular_prism-back-18
  object:
    shape: triangular_prism
    mass: 0.41651127773698154
    friction: 0.7128503466280776
  sensor_noise: 0.530414110447025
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
    magnitude: 4.712742181893895
    onset: 0.5
    duration: 1.6199421696824512
    rise: 0.42876639157208984
    off_axis_deg: 3.0265482170066083
    tremor: 0.058250960201471164
  label: back
  faults: []
- name: triangular_prism-back-19
  object:
    shape: triangular_prism
    mass: 0.12876604369001368
    friction: 1.467271233236481
  sensor_noise: 1.3996197716052885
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
    magnitude: 4.6717064539915665
    onset: 0.5
    duration: 1.5745451841920168
    rise: 0.6939804253704767
    off_axis_deg: 14.357650244849204
    tremor: 0.004674491235589491
  label: back
  faults: []
- name: triangular_prism-back-20
  object:
    shape: triangular_prism
    mass: 0.4224658409514947
    friction: 1.1018399702546247
  sensor_noise: 1.9648149344515211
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
    magnitude: 4.655221409717453
    onset: 0.5
    duration: 2.1865719719216705
    rise: 0.7869523366067253
    off_axis_deg: 8.431737494814085
    tremor: 0.03650993050458113
  label: back
  faults: []
- name: triangular_prism-back-21
  object:
    shape: triangular_prism
    mass: 0.2080611209961991
    friction: 1.0371953739236401
  sensor_noise: 1.836833144469325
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
    magnitude: 3.81449597465287
    onset: 0.5
    duration: 1.7650700670154453
    rise: 0.7830617179350847
    off_axis_deg: 19.687918796045278
    tremor: 0.06673109441875942
  label: back
  faults: []
- name: triangular_prism-back-22
  object:
    shape: triangular_prism
    mass: 0.3865480273405396
    friction: 1.2948138434669816
  sensor_noise: 0.8122124543502112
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
    magnitude: 1.553325826052875
    onset: 0.5
    duration: 1.4737731575852249
    rise: 0.4110828285051942
    off_axis_deg: 13.937323401459341
    tremor: 0.03200700125378684
  label: back
  faults: []
- name: triangular_prism-back-23
  object:
    shape: triangular_prism
    mass: 0.24812290497009104
    friction: 1.3035132936336278
  sensor_noise: 1.9662388152509647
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
    magnitude: 1.2575556781621269
    onset: 0.5
    duration: 1.894991692375891
    rise: 0.5275595219555954
    off_axis_deg: 4.351215456984083
    tremor: 0.05294245209222139
  label: back
  faults: []
- name: triangular_prism-front-0
  object:
    shape: triangular_prism
    mass: 0.07284475574617992
    friction: 0.5814670054044245
  sensor_noise: 1.861662954832672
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
    magnitude: 4.439872363033204
    onset: 0.5
    duration: 1.6247987173680516
    rise: 0.26361064057899597
    off_axis_deg: 15.267488191909868
    tremor: 0.027104619980791035
  label: front
  faults: []
- name: triangular_prism-front-1
  object:
    shape: triangular_prism
    mass: 0.10104124773836073
    friction: 1.3274137683540195
  sensor_noise: 1.6938883568192424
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
    magnitude: 4.798124842424857
    onset: 0.5
    duration: 2.17545038422442
    rise: 0.7226774071443869
    off_axis_deg: 17.779015172450794
    tremor: 0.017658758704897526
  label: front
  faults: []
- name: triangular_prism-front-2
  object:
    shape: triangular_prism
    mass: 0.4876805313707446
    friction: 0.7289751764787915
  sensor_noise: 1.674727897471654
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
    magnitude: 4.7081380677617695
    onset: 0.5
    duration: 1.864070833209176
    rise: 0.42200668084106313
    off_axis_deg: 1.0121602289494525
    tremor: 0.045529773344121886
  label: front
  faults: []
- name: triangular_prism-front-3
  object:
    shape: triangular_prism
    mass: 0.11886883696318229
    friction: 1.0533602929465795
  sensor_noise: 1.2208571872172127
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
    magnitude: 4.450747298581831
    onset: 0.5
    duration: 1.4953407197925124
    rise: 0.6766278998728226
    off_axis_deg: 13.094202767992108
    tremor: 0.05104181827289057
  label: front
  faults: []
- name: triangular_prism-front-4
  object:
    shape: triangular_prism
    mass: 0.12834604830437696
    friction: 0.8822562018671909
  sensor_noise: 1.7815606657871925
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
    magnitude: 2.1854567154271454
    onset: 0.5
    duration: 1.0620249689005927
    rise: 0.20285834285428397
    off_axis_deg: 16.85233754647041
    tremor: 0.07188988702481458
  label: front
  faults: []
- name: triangular_prism-front-5
  object:
    shape: triangular_prism
    mass: 0.20174302440996333
    friction: 1.2520283500556748
  sensor_noise: 0.5395201257826701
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
    magnitude: 4.906206792654189
    onset: 0.5
    duration: 1.222057399426826
    rise: 0.3486275835981951
    off_axis_deg: 18.767225085086213
    tremor: 0.07490208314681983
  label: front
  faults: []
- name: triangular_prism-front-6
  object:
    shape: triangular_prism
    mass: 0.3461473030738404
    friction: 0.9197140486123461
  sensor_noise: 0.8439778913633207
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
    magnitude: 2.140541324876578
    onset: 0.5
    duration: 1.7524750779887313
    rise: 0.6930537919170439
    off_axis_deg: 14.499404237989953
    tremor: 0.00025142086080316874
  label: front
  faults: []
- name: triangular_prism-front-7
  object:
    shape: triangular_prism
    mass: 0.2991038065309947
    friction: 1.2307059381173258
  sensor_noise: 1.0990589754845161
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
    magnitude: 2.260671096916674
    onset: 0.5
    duration: 1.6651307014051862
    rise: 0.49358340309511234
    off_axis_deg: 8.338941632854688
    tremor: 0.03244540258624899
  label: front
  faults: []
- name: triangular_prism-front-8
  object:
    shape: triangular_prism
    mass: 0.4582732457292325
    friction: 1.0841862110304505
  sensor_noise: 0.9453926596522351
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
    magnitude: 4.630728248640578
    onset: 0.5
    duration: 1.351243172544771
    rise: 0.2783051146771083
    off_axis_deg: 2.435306983492669
    tremor: 0.0739390578290643
  label: front
  faults: []
- name: triangular_prism-front-9
  object:
    shape: triangular_prism
    mass: 0.25224001057743034
    friction: 0.9241807348278649
  sensor_noise: 1.961304218024294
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
    magnitude: 4.851213695524731
    onset: 0.5
    duration: 1.6527337269979514
    rise: 0.34883548497773803
    off_axis_deg: 12.2027557500967
    tremor: 0.03367230220160303
  label: front
  faults: []
- name: triangular_prism-front-10
  object:
    shape: triangular_prism
    mass: 0.37085929450195115
    friction: 1.281381757304258
  sensor_noise: 1.9491385308256342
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
    magnitude: 2.2632258500149907
    onset: 0.5
    duration: 1.8048151255201064
    rise: 0.796237729546351
    off_axis_deg: 11.767764085036399
    tremor: 0.06312682384217128
  label: front
  faults: []
- name: triangular_prism-front-11
  object:
    shape: triangular_prism
    mass: 0.10813207175773759
    friction: 1.3335072389956315
  sensor_noise: 0.7935650113924086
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
    magnitude: 1.3603369743611857
    onset: 0.5
    duration: 1.68575069510009
    rise: 0.6862706443135564
    off_axis_deg: 0.012644960669763172
    tremor: 0.05782123919359334
  label: front
  faults: []
- name: triangular_prism-front-12
  object:
    shape: triangular_prism
    mass: 0.4458725363353819
    friction: 1.1850810454544458
  sensor_noise: 0.5363740153571095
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
    magnitude: 3.168216776144548
    onset: 0.5
    duration: 1.7667209515005828
    rise: 0.7143450050370899
    off_axis_deg: 10.518546995817061
    tremor: 0.05419127968599833
  label: front
  faults: []
- name: triangular_prism-front-13
  object:
    shape: triangular_prism
    mass: 0.12002003314944917
    friction: 0.8352440939764274
  sensor_noise: 1.5851026910480526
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
    magnitude: 1.066652810540659
    onset: 0.5
    duration: 1.968915022984214
    rise: 0.7733979642786522
    off_axis_deg: 4.815574002708711
    tremor: 0.0027604961310343425
  label: front
  faults: []
- name: triangular_prism-front-14
  object:
    shape: triangular_prism
    mass: 0.22959041471389463
    friction: 0.9479478537328083
  sensor_noise: 0.6605880819533181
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
    magnitude: 1.1273644146868773
    onset: 0.5
    duration: 1.663109335223695
    rise: 0.7643203287403464
    off_axis_deg: 19.36600360666355
    tremor: 0.07437366560570662
  label: front
  faults: []
- name: triangular_prism-front-15
  object:
    shape: triangular_prism
    mass: 0.27664231297506914
    friction: 1.2793010663564828
  sensor_noise: 0.6420203257390573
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
    magnitude: 1.032295764894264
    onset: 0.5
    duration: 1.5600832299722156
    rise: 0.3193671475909004
    off_axis_deg: 3.5898720740108936
    tremor: 0.04996059332885142
  label: front
  faults: []
- name: triangular_prism-front-16
  object:
    shape: triangular_prism
    mass: 0.41917598456909383
    friction: 0.5671881197078571
  sensor_noise: 0.7430545150928994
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
    magnitude: 1.7703302568405626
    onset: 0.5
    duration: 1.6995999681415928
    rise: 0.741705346723931
    off_axis_deg: 14.337318611538613
    tremor: 0.012142279802127148
  label: front
  faults: []
- name: triangular_prism-front-17
  object:
    shape: triangular_prism
    mass: 0.4772542572426365
    friction: 1.1813666786682142
  sensor_noise: 1.6504174797900104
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
    magnitude: 3.8472234344250227
    onset: 0.5
    duration: 1.346998480597036
    rise: 0.29652530651496456
    off_axis_deg: 10.029196698185157
    tremor: 0.057802013210301297
  label: front
  faults: []
- name: triangular_prism-front-18
  object:
    shape: triangular_prism
    mass: 0.3539559302155183
    friction: 0.9106388647107755
  sensor_noise: 1.783122237417955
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
    magnitude: 2.443920858141527
    onset: 0.5
    duration: 1.3151826329942464
    rise: 0.2914021006862469
    off_axis_deg: 18.252339204227884
    tremor: 0.0704931290659818
  label: front
  faults: []
- name: triangular_prism-front-19
  object:
    shape: triangular_prism
    mass: 0.3383937956043267
    friction: 0.5354435035750506
  sensor_noise: 0.6450827017272978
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
    magnitude: 2.7439757070000597
    onset: 0.5
    duration: 1.742983687513806
    rise: 0.2791548283859776
    off_axis_deg: 1.8260679063384289
    tremor: 0.004052808822354655
  label: front
  faults: []
- name: triangular_prism-front-20
  object:
    shape: triangular_prism
    mass: 0.22568487061398435
    friction: 0.5231978698798349
  sensor_noise: 0.5745521036151755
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
    magnitude: 3.1017070110169165
    onset: 0.5
    duration: 1.3104812644856627
    rise: 0.41043205232922375
    off_axis_deg: 15.269753550993777
    tremor: 0.07109345167390937
  label: front
  faults: []
- name: triangular_prism-front-21
  object:
    shape: triangular_prism
    mass: 0.4367240899526431
    friction: 0.6982901876963389
  sensor_noise: 0.5232144308249689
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
    magnitude: 3.310916863184462
    onset: 0.5
    duration: 1.6518234739036912
    rise: 0.4247700634527535
    off_axis_deg: 3.782511624512719
    tremor: 0.06064005388976325
  label: front
  faults: []
- name: triangular_prism-front-22
  object:
    shape: triangular_prism
    mass: 0.35476328310843597
    friction: 1.129891595447687
  sensor_noise: 1.0316489523209973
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
    magnitude: 4.550679260070021
    onset: 0.5
    duration: 1.9459180921276595
    rise: 0.5224336122691193
    off_axis_deg: 2.8520464202006712
    tremor: 0.0047700351420788415
  label: front
  faults: []
- name: triangular_prism-front-23
  object:
    shape: triangular_prism
    mass: 0.34034390331009773
    friction: 1.3258049532194631
  sensor_noise: 1.804037848750892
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
    magnitude: 1.4945609009421106
    onset: 0.5
    duration: 1.4532740813092382
    rise: 0.31379457298140917
    off_axis_deg: 19.8349805943648
    tremor: 0.020003767775372286
  label: front
  faults: []
- name: triangular_prism-up-0
  object:
    shape: triangular_prism
    mass: 0.2636427619000083
    friction: 0.7168172515114164
  sensor_noise: 1.9574715497068504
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
    magnitude: 4.428890629810404
    onset: 0.5
    duration: 1.491207846976216
    rise: 0.6497870577764564
    off_axis_deg: 19.089380554735055
    tremor: 0.0359294013673176
  label: up
  faults: []
- name: triangular_prism-up-1
  object:
    shape: triangular_prism
    mass: 0.46533806274032996
    friction: 1.110341331370603
  sensor_noise: 0.7086933711350457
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
    magnitude: 1.4767379344511324
    onset: 0.5
    duration: 1.4195066555489957
    rise: 0.20998203339378713
    off_axis_deg: 5.129819846209571
    tremor: 0.008490611893438266
  label: up
  faults: []
- name: triangular_prism-up-2
  object:
    shape: triangular_prism
    mass: 0.3798604501897139
    friction: 0.6671928797015906
  sensor_noise: 0.9265845758765228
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
    magnitude: 3.732562402711313
    onset: 0.5
    duration: 1.048802526052787
    rise: 0.2391176397476692
    off_axis_deg: 19.938167628884294
    tremor: 0.028092282671584635
  label: up
  faults: []
- name: triangular_prism-up-3
  object:
    shape: triangular_prism
    mass: 0.2329981439899496
    friction: 0.5645503830894008
  sensor_noise: 0.887517449145903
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
    magnitude: 3.4086914293113546
    onset: 0.5
    duration: 2.0159111224430264
    rise: 0.6087605647890155
    off_axis_deg: 14.436121459111583
    tremor: 0.013517467399574361
  label: up
  faults: []
- name: triangular_prism-up-4
  object:
    shape: triangular_prism
    mass: 0.14523228260974913
    friction: 0.5211117445863114
  sensor_noise: 0.8614183044170233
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
    magnitude: 1.076762108850843
    onset: 0.5
    duration: 1.099105385478155
    rise: 0.28521073612217995
    off_axis_deg: 16.462050049527917
    tremor: 0.0009883952812023988
  label: up
  faults: []
- name: triangular_prism-up-5
  object:
    shape: triangular_prism
    mass: 0.2904820668876142
    friction: 0.7388693119998812
  sensor_noise: 1.60529538937659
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
    magnitude: 1.0861483927096058
    onset: 0.5
    duration: 1.8187811810812504
    rise: 0.5044590475409283
    off_axis_deg: 14.055178634950058
    tremor: 0.034220081093595076
  label: up
  faults: []
- name: triangular_prism-up-6
  object:
    shape: triangular_prism
    mass: 0.34268116562854534
    friction: 0.8979154656683692
  sensor_noise: 0.7256259006111254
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
    magnitude: 2.6228091727240117
    onset: 0.5
    duration: 1.2734349917392689
    rise: 0.3915357038642902
    off_axis_deg: 10.277167395230169
    tremor: 0.0253020596849477
  label: up
  faults: []
- name: triangular_prism-up-7
  object:
    shape: triangular_prism
    mass: 0.24259612144392045
    friction: 1.2358472395743925
  sensor_noise: 1.8741827575689955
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
    magnitude: 2.2762023646100364
    onset: 0.5
    duration: 1.4460009319590053
    rise: 0.5930249848963075
    off_axis_deg: 5.723074437942131
    tremor: 0.06822453300408704
  label: up
  faults: []
- name: triangular_prism-up-8
  object:
    shape: triangular_prism
    mass: 0.41762975907621636
    friction: 0.9596458763176444
  sensor_noise: 1.8684142521213933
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
    magnitude: 2.7731636173930743
    onset: 0.5
    duration: 2.1034180937080325
    rise: 0.6741494158021479
    off_axis_deg: 13.408571995909542
    tremor: 0.03348094252273273
  label: up
  faults: []
- name: triangular_prism-up-9
  object:
    shape: triangular_prism
    mass: 0.22501850847886434
    friction: 0.7087246185268014
  sensor_noise: 0.7198188893666793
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
    magnitude: 2.7943988618636477
    onset: 0.5
    duration: 1.898886716076245
    rise: 0.40363708194487236
    off_axis_deg: 14.283873100435276
    tremor: 0.012704522784260668
  label: up
  faults: []
- name: triangular_prism-up-10
  object:
    shape: triangular_prism
    mass: 0.13974722109144316
    friction: 0.7906296681607187
  sensor_noise: 0.5845544421872659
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
    magnitude: 2.4989845593765145
    onset: 0.5
    duration: 1.5976876989353834
    rise: 0.5261595509147716
    off_axis_deg: 4.306704965924098
    tremor: 0.001441408922601175
  label: up
  faults: []
- name: triangular_prism-up-11
  object:
    shape: triangular_prism
    mass: 0.07431241179588854
    friction: 0.802159992484908
  sensor_noise: 1.560979782375884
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
    magnitude: 2.5807694816787943
    onset: 0.5
    duration: 1.1312667003966959
    rise: 0.3089156872589364
    off_axis_deg: 14.71657725680303
    tremor: 0.07263741065703863
  label: up
  faults: []
- name: triangular_prism-up-12
  object:
    shape: triangular_prism
    mass: 0.060839923523043106
    friction: 1.1758933054994791
  sensor_noise: 1.8706636303425717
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
    magnitude: 1.3367954669703943
    onset: 0.5
    duration: 1.962470802825453
    rise: 0.7987284221506319
    off_axis_deg: 13.584536288654828
    tremor: 0.03666533694907141
  label: up
  faults: []
- name: triangular_prism-up-13
  object:
    shape: triangular_prism
    mass: 0.1942504759723051
    friction: 0.911708986284267
  sensor_noise: 0.7820596206542967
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
    magnitude: 3.7239007001709576
    onset: 0.5
    duration: 2.118361743892698
    rise: 0.7079264685522122
    off_axis_deg: 3.118616303790225
    tremor: 0.052630887632404415
  label: up
  faults: []
- name: triangular_prism-up-14
  object:
    shape: triangular_prism
    mass: 0.08827270181304867
    friction: 1.4986197533549037
  sensor_noise: 1.865716984664559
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
    magnitude: 4.4465155546428985
    onset: 0.5
    duration: 1.5550886624090696
    rise: 0.3941985162877779
    off_axis_deg: 11.369232606014805
    tremor: 0.04334037502945704
  label: up
  faults: []
- name: triangular_prism-up-15
  object:
    shape: triangular_prism
    mass: 0.3545284897639767
    friction: 0.8308919106869002
  sensor_noise: 1.262015852544724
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
    magnitude: 4.526096939973201
    onset: 0.5
    duration: 1.471092061380334
    rise: 0.45910471217365356
    off_axis_deg: 15.630172486956123
    tremor: 0.013710239413871141
  label: up
  faults: []
- name: triangular_prism-up-16
  object:
    shape: triangular_prism
    mass: 0.18444115085120422
    friction: 1.1016792138578673
  sensor_noise: 1.411917725297207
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
    magnitude: 3.6254933190008956
    onset: 0.5
    duration: 1.580101423787673
    rise: 0.767792938826642
    off_axis_deg: 4.447845279354352
    tremor: 0.0009468992308419022
  label: up
  faults: []
- name: triangular_prism-up-17
  object:
    shape: triangular_prism
    mass: 0.08652053026633903
    friction: 1.0381532164588438
  sensor_noise: 1.6526792351195683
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
    magnitude: 1.4398757700146003
    onset: 0.5
    duration: 1.7166719548360105
    rise: 0.6317342196021127
    off_axis_deg: 11.767407211223036
    tremor: 0.014667188173070791
  label: up
  faults: []
- name: triangular_prism-up-18
  object:
    shape: triangular_prism
    mass: 0.3690623064778974
    friction: 1.206632805055471
  sensor_noise: 1.8126050777978984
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
    magnitude: 3.013986076965215
    onset: 0.5
    duration: 1.7255361590051899
    rise: 0.7294376978043244
    off_axis_deg: 2.001704879775077
    tremor: 0.05479434696829018
  label: up
  faults: []
- name: triangular_prism-up-19
  object:
    shape: triangular_prism
    mass: 0.050681293713094815
    friction: 1.0614152661213456
  sensor_noise: 1.0917961481167495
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
    magnitude: 4.342902848124984
    onset: 0.5
    duration: 1.7594720996036917
    rise: 0.49003027913625957
    off_axis_deg: 13.87294865425626
    tremor: 0.04545391027085176
  label: up
  faults: []
- name: triangular_prism-up-20
  object:
    shape: triangular_prism
    mass: 0.29181968637676853
    friction: 1.2310482902483733
  sensor_noise: 1.2631977757395112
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
    magnitude: 1.115645649689906
    onset: 0.5
    duration: 1.7682218065008475
    rise: 0.583329873956111
    off_axis_deg: 18.261608244569864
    tremor: 0.053081254539401296
  label: up
  faults: []
- name: triangular_prism-up-21
  object:
    shape: triangular_prism
    mass: 0.21978944400441308
    friction: 1.4096593453215762
  sensor_noise: 1.8326431446831428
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
    magnitude: 2.624528418686287
    onset: 0.5
    duration: 1.3344896396936994
    rise: 0.44545451791938984
    off_axis_deg: 8.151459326675228
    tremor: 0.04106118844973802
  label: up
  faults: []
- name: triangular_prism-up-22
  object:
    shape: triangular_prism
    mass: 0.25498875717922675
    friction: 1.4918574286408814
  sensor_noise: 1.5732469926847643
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
    magnitude: 2.2894744526167052
    onset: 0.5
    duration: 1.970173394066423
    rise: 0.5015684392736436
    off_axis_deg: 17.72113360930035
    tremor: 0.02323332268712143
  label: up
  faults: []
- name: triangular_prism-up-23
  object:
    shape: triangular_prism
    mass: 0.22605785581068
    friction: 0.5041991702933513
  sensor_noise: 1.7623441372798374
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
    magnitude: 3.715192486355251
    onset: 0.5
    duration: 2.149851961793033
    rise: 0.7117484138294445
    off_axis_deg: 15.395134767448669
    tremor: 0.020572387521942695
  label: up
  faults: []
- name: triangular_prism-down-0
  object:
    shape: triangular_prism
    mass: 0.20685897236566148
    friction: 0.6306691269011463
  sensor_noise: 0.6967182564704048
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
    magnitude: 2.1688706823414057
    onset: 0.5
    duration: 1.562259929316102
    rise: 0.3627306695179292
    off_axis_deg: 11.545383195729912
    tremor: 0.026624483593502647
  label: down
  faults: []
- name: triangular_prism-down-1
  object:
    shape: triangular_prism
    mass: 0.3112531963055644
    friction: 1.2865259029732095
  sensor_noise: 1.9977871867362162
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
    magnitude: 3.0097587222602904
    onset: 0.5
    duration: 1.7136570688486195
    rise: 0.7271355342963826
    off_axis_deg: 15.39445602447868
    tremor: 0.0014835196265056538
  label: down
  faults: []
- name: triangular_prism-down-2
  object:
    shape: triangular_prism
    mass: 0.13792128895149833
    friction: 0.9101044166612748
  sensor_noise: 1.8984830922214897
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
    magnitude: 4.47562275280952
    onset: 0.5
    duration: 1.766322114943177
    rise: 0.5369928876325184
    off_axis_deg: 11.933158992729995
    tremor: 0.04322427791273675
  label: down
  faults: []
- name: triangular_prism-down-3
  object:
    shape: triangular_prism
    mass: 0.062353759525137525
    friction: 1.4310766684212177
  sensor_noise: 1.1658284375518397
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
    magnitude: 2.7135610107647423
    onset: 0.5
    duration: 2.1136649299140498
    rise: 0.7777781023682746
    off_axis_deg: 10.646212812828042
    tremor: 0.060474656832909306
  label: down
  faults: []
- name: triangular_prism-down-4
  object:
    shape: triangular_prism
    mass: 0.333286398796984
    friction: 0.7196835014818634
  sensor_noise: 0.753206663901083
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
    magnitude: 3.957325917629374
    onset: 0.5
    duration: 1.7442139078322967
    rise: 0.39322406798897946
    off_axis_deg: 1.4147239951775425
    tremor: 0.053103058323431575
  label: down
  faults: []
- name: triangular_prism-down-5
  object:
    shape: triangular_prism
    mass: 0.2804285017295336
    friction: 1.1498803784087346
  sensor_noise: 1.4014385744608637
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
    magnitude: 4.413132097052648
    onset: 0.5
    duration: 1.8735629153754003
    rise: 0.7343696268692645
    off_axis_deg: 6.489703340864496
    tremor: 0.07380356002390422
  label: down
  faults: []
- name: triangular_prism-down-6
  object:
    shape: triangular_prism
    mass: 0.3398959323187238
    friction: 1.4363453845295437
  sensor_noise: 0.9461728861154513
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
    magnitude: 1.27564213815731
    onset: 0.5
    duration: 2.2785929119435844
    rise: 0.7878771835537082
    off_axis_deg: 9.575635762102287
    tremor: 0.07995442694387055
  label: down
  faults: []
- name: triangular_prism-down-7
  object:
    shape: triangular_prism
    mass: 0.2751229039014149
    friction: 1.3650520431742112
  sensor_noise: 1.9339477017052698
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
    magnitude: 3.053278052064233
    onset: 0.5
    duration: 1.9501345872622007
    rise: 0.5521680392956154
    off_axis_deg: 2.8951744814893
    tremor: 0.020596437047062894
  label: down
  faults: []
- name: triangular_prism-down-8
  object:
    shape: triangular_prism
    mass: 0.23982586660441108
    friction: 1.4329270222135122
  sensor_noise: 1.904269581796024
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
    magnitude: 2.2004712080626496
    onset: 0.5
    duration: 1.9021044606766961
    rise: 0.7703741787017693
    off_axis_deg: 12.206309432726902
    tremor: 0.025991891567012593
  label: down
  faults: []
- name: triangular_prism-down-9
  object:
    shape: triangular_prism
    mass: 0.343033280296422
    friction: 0.9406375583666958
  sensor_noise: 1.3480441524104434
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
    magnitude: 3.842893909533398
    onset: 0.5
    duration: 1.8672294581480968
    rise: 0.39578561759268005
    off_axis_deg: 3.1119559113875006
    tremor: 0.04649326027039885
  label: down
  faults: []
- name: triangular_prism-down-10
  object:
    shape: triangular_prism
    mass: 0.14216325591659867
    friction: 0.5409534220186798
  sensor_noise: 1.3521056917448804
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
    magnitude: 1.8617147051330027
    onset: 0.5
    duration: 1.28475371279086
    rise: 0.4213465813604398
    off_axis_deg: 5.22989717948251
    tremor: 0.015312429184799177
  label: down
  faults: []
- name: triangular_prism-down-11
  object:
    shape: triangular_prism
    mass: 0.44859878916569473
    friction: 0.9548232790505676
  sensor_noise: 0.8875783710299592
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
    magnitude: 3.063966362957013
    onset: 0.5
    duration: 1.9030209058005256
    rise: 0.7444074083726517
    off_axis_deg: 17.532864533882908
    tremor: 0.019042715491822886
  label: down
  faults: []
- name: triangular_prism-down-12
  object:
    shape: triangular_prism
    mass: 0.26572962998737854
    friction: 1.3719764975493778
  sensor_noise: 1.162722767732992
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
    magnitude: 4.012413612438264
    onset: 0.5
    duration: 1.673350542935167
    rise: 0.28282668249307297
    off_axis_deg: 12.061075830688761
    tremor: 0.03913547299032514
  label: down
  faults: []
- name: triangular_prism-down-13
  object:
    shape: triangular_prism
    mass: 0.12630790020305385
    friction: 1.3508585888036935
  sensor_noise: 1.8196934108663747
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
    magnitude: 4.488856925465912
    onset: 0.5
    duration: 1.8740455122081372
    rise: 0.7791234377848604
    off_axis_deg: 3.1608245300862547
    tremor: 0.0009618085944451593
  label: down
  faults: []
- name: triangular_prism-down-14
  object:
    shape: triangular_prism
    mass: 0.32602397271293493
    friction: 0.597244050171144
  sensor_noise: 1.6264413192379121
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
    magnitude: 4.2240856684844506
    onset: 0.5
    duration: 1.9749021864853789
    rise: 0.7187741406485806
    off_axis_deg: 0.05412456707116542
    tremor: 0.06263816188704023
  label: down
  faults: []
- name: triangular_prism-down-15
  object:
    shape: triangular_prism
    mass: 0.20695566789244252
    friction: 1.4826275892689003
  sensor_noise: 1.1075749596321942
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
    magnitude: 3.7168484312089514
    onset: 0.5
    duration: 1.5520928531816243
    rise: 0.24783757609499618
    off_axis_deg: 15.684151614454962
    tremor: 0.010940462026948285
  label: down
  faults: []
- name: triangular_prism-down-16
  object:
    shape: triangular_prism
    mass: 0.2552922443212917
    friction: 0.6813682759467118
  sensor_noise: 1.245202482752362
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
    magnitude: 2.535720521474033
    onset: 0.5
    duration: 1.575566464455976
    rise: 0.23007204753906207
    off_axis_deg: 18.765856901687613
    tremor: 0.0048360416780025076
  label: down
  faults: []
- name: triangular_prism-down-17
  object:
    shape: triangular_prism
    mass: 0.2991260142029191
    friction: 0.8072689262991563
  sensor_noise: 1.2466721722316934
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
    magnitude: 4.830020700192934
    onset: 0.5
    duration: 1.349825381235259
    rise: 0.5449691572549359
    off_axis_deg: 7.620574180330624
    tremor: 0.05683263001300084
  label: down
  faults: []
- name: triangular_prism-down-18
  object:
    shape: triangular_prism
    mass: 0.25887289656342644
    friction: 1.1798523144425617
  sensor_noise: 1.6791651462436148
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
    magnitude: 4.896414570822364
    onset: 0.5
    duration: 1.8341361842523247
    rise: 0.49843373491066584
    off_axis_deg: 16.176583426650158
    tremor: 0.04814134750704437
  label: down
  faults: []
- name: triangular_prism-down-19
  object:
    shape: triangular_prism
    mass: 0.1016006463659848
    friction: 1.3319431738892595
  sensor_noise: 1.8475611020018414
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
    magnitude: 4.5079634250444505
    onset: 0.5
    duration: 1.6420597679246698
    rise: 0.6569697183027337
    off_axis_deg: 5.748946885495618
    tremor: 0.07459779245057602
  label: down
  faults: []
- name: triangular_prism-down-20
  object:
    shape: triangular_prism
    mass: 0.20927916990382905
    friction: 0.9675583815795943
  sensor_noise: 0.5155201527857682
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
    magnitude: 4.652365299061875
    onset: 0.5
    duration: 1.2315538121010707
    rise: 0.3490952734942486
    off_axis_deg: 13.240865084494224
    tremor: 0.07761998192601278
  label: down
  faults: []
- name: triangular_prism-down-21
  object:
    shape: triangular_prism
    mass: 0.20901606992706911
    friction: 1.2847439619550003
  sensor_noise: 1.7350477256183134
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
    magnitude: 1.5614122299266606
    onset: 0.5
    duration: 1.499167102027526
    rise: 0.4230356285072806
    off_axis_deg: 15.94355626412569
    tremor: 0.025968448851295615
  label: down
  faults: []
- name: triangular_prism-down-22
  object:
    shape: triangular_prism
    mass: 0.31863111223694035
    friction: 1.0004840418045045
  sensor_noise: 0.6681715577908649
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
    magnitude: 3.5751335541571923
    onset: 0.5
    duration: 1.1828176828964245
    rise: 0.35082529952177083
    off_axis_deg: 7.09543632169948
    tremor: 0.002971235889397921
  label: down
  faults: []
- name: triangular_prism-down-23
  object:
    shape: triangular_prism
    mass: 0.06108468517789784
    friction: 0.8368687792023997
  sensor_noise: 1.9496653206987138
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
    magnitude: 2.3029268475481555
    onset: 0.5
    duration: 1.6866063348397078
    rise: 0.22350051067886156
    off_axis_deg: 4.975692226323137
    tremor: 0.016016352177245095
  label: down
  faults: []
- name: triangular_prism-joint_grasp-0
  object:
    shape: triangular_prism
    mass: 0.4313658723693527
    friction: 1.3247498635199872
  sensor_noise: 0.885156052627576
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1490690356934231
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0552568518446659
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-1
  object:
    shape: triangular_prism
    mass: 0.4679329832429372
    friction: 1.4463213249770335
  sensor_noise: 1.047984404514333
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.462032165409632
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.023286444391722397
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-2
  object:
    shape: triangular_prism
    mass: 0.05785045638696254
    friction: 0.66227725858048
  sensor_noise: 1.4311586920434018
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1280651217271619
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08387271159048303
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-3
  object:
    shape: triangular_prism
    mass: 0.4193287671456639
    friction: 0.9808834122550378
  sensor_noise: 1.7750613241643751
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.11718991435920759
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08847796360149279
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-4
  object:
    shape: triangular_prism
    mass: 0.4219876571302489
    friction: 0.5893091810175166
  sensor_noise: 0.8399169188027569
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3841350428375646
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06258105286919796
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-5
  object:
    shape: triangular_prism
    mass: 0.4890105489659731
    friction: 0.6072197316578894
  sensor_noise: 0.7910490999054132
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.30971795491664666
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.026848560483712713
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-6
  object:
    shape: triangular_prism
    mass: 0.3837274012043036
    friction: 1.4069948681406257
  sensor_noise: 1.712866663774341
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.17234429285194885
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.022311740600257784
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-7
  object:
    shape: triangular_prism
    mass: 0.18493965239306231
    friction: 1.2249026396850407
  sensor_noise: 0.6791240041242462
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1599357449798432
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07508927957911041
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-8
  object:
    shape: triangular_prism
    mass: 0.054921643882522714
    friction: 0.8846762040481516
  sensor_noise: 0.7234657139740455
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.35331331464524895
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09376816257566262
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-9
  object:
    shape: triangular_prism
    mass: 0.22882283774708934
    friction: 1.328447638090698
  sensor_noise: 1.1800705436424794
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.42590007574114075
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.028075089102699867
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-10
  object:
    shape: triangular_prism
    mass: 0.10882945073050858
    friction: 0.9253789976189805
  sensor_noise: 1.5994137531057027
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.36387700702064674
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08548469330634843
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-11
  object:
    shape: triangular_prism
    mass: 0.060464654128493084
    friction: 1.2376524350987452
  sensor_noise: 1.4206022571134418
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.11483234657705643
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0488251584828962
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-12
  object:
    shape: triangular_prism
    mass: 0.3892351607833853
    friction: 0.9561147107702822
  sensor_noise: 0.6448841100320696
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3721317677344763
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.043867546052246326
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-13
  object:
    shape: triangular_prism
    mass: 0.2603239402768146
    friction: 1.2059130404917608
  sensor_noise: 1.008945552338001
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.107586392861454
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07134135450896796
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-14
  object:
    shape: triangular_prism
    mass: 0.4560402989844661
    friction: 1.4203602473548713
  sensor_noise: 1.7727981586024963
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3196195941013812
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05352178891981205
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-15
  object:
    shape: triangular_prism
    mass: 0.4039006593669824
    friction: 1.1467238103900872
  sensor_noise: 1.8075621607063075
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.29966275734194664
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.028294379676285866
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-16
  object:
    shape: triangular_prism
    mass: 0.23969590812333225
    friction: 0.923360354402392
  sensor_noise: 1.3818766263095426
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3461955533893186
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.051301262189930766
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-17
  object:
    shape: triangular_prism
    mass: 0.4551508836850813
    friction: 1.2874559361724236
  sensor_noise: 1.6566921703804762
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.27058192640582934
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07499047705717847
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-18
  object:
    shape: triangular_prism
    mass: 0.16083016704949124
    friction: 1.181113785609928
  sensor_noise: 0.7481483569860301
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.22645694723126555
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04394421444100571
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-19
  object:
    shape: triangular_prism
    mass: 0.19835310260260774
    friction: 1.2434709823668777
  sensor_noise: 0.8186599134765992
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.17382734770651087
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0727127001188217
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-20
  object:
    shape: triangular_prism
    mass: 0.08734904245165262
    friction: 1.251469174607811
  sensor_noise: 0.8779653321473226
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1420745975440495
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.02816626766589215
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-21
  object:
    shape: triangular_prism
    mass: 0.44310267817856286
    friction: 0.7016922948076294
  sensor_noise: 0.9542530337664021
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.17070809567140327
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03503515089368113
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-22
  object:
    shape: triangular_prism
    mass: 0.4342299278722157
    friction: 1.1597376014543948
  sensor_noise: 1.6134643037271426
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4316734559858777
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.054926113726633224
  label: joint_grasp
  faults: []
- name: triangular_prism-joint_grasp-23
  object:
    shape: triangular_prism
    mass: 0.24241049573515017
    friction: 0.5824408056097666
  sensor_noise: 1.7278357977841383
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.27550685134145436
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07034577478154258
  label: joint_grasp
  faults: []
- name: triangular_prism-twist-0
  object:
    shape: triangular_prism
    mass: 0.1771148016014802
    friction: 0.791555887093091
  sensor_noise: 1.9237956027932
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
    magnitude: 0.011132352698636333
    onset: 0.5
    duration: 1.339185637108696
    rise: 0.2336464615284094
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-1
  object:
    shape: triangular_prism
    mass: 0.05187436587673015
    friction: 0.8527040702984445
  sensor_noise: 1.4513880497568832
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
    magnitude: 0.03932993763154983
    onset: 0.5
    duration: 1.298044981612131
    rise: 0.4990453580696797
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-2
  object:
    shape: triangular_prism
    mass: 0.15173947380114938
    friction: 0.587998625992605
  sensor_noise: 1.1384112224581862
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
    magnitude: 0.028618657357625393
    onset: 0.5
    duration: 1.5547086693628076
    rise: 0.43516726226316077
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-3
  object:
    shape: triangular_prism
    mass: 0.060236945392332084
    friction: 1.398540712797101
  sensor_noise: 1.550271443623237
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
    magnitude: 0.015906074299456674
    onset: 0.5
    duration: 1.0503028719702519
    rise: 0.2492948375903084
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-4
  object:
    shape: triangular_prism
    mass: 0.4924199497506043
    friction: 0.6618317104019246
  sensor_noise: 1.5641760270364462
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
    magnitude: 0.01017123717507982
    onset: 0.5
    duration: 1.5332308236756824
    rise: 0.5164883731232297
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-5
  object:
    shape: triangular_prism
    mass: 0.47550180164216166
    friction: 1.4393545096490679
  sensor_noise: 1.8289163036325051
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
    magnitude: 0.03730022797429808
    onset: 0.5
    duration: 1.2714368277882402
    rise: 0.39604800823201713
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-6
  object:
    shape: triangular_prism
    mass: 0.08940860736272768
    friction: 0.565329659589016
  sensor_noise: 0.5058844326518998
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
    magnitude: 0.03505057969168348
    onset: 0.5
    duration: 0.9964048378709676
    rise: 0.2250129171450575
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-7
  object:
    shape: triangular_prism
    mass: 0.43566492084563113
    friction: 0.6920825760042242
  sensor_noise: 0.6922150552819076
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
    magnitude: 0.017351901234828424
    onset: 0.5
    duration: 1.3181653209525155
    rise: 0.404982541294593
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-8
  object:
    shape: triangular_prism
    mass: 0.3514727762289913
    friction: 1.084305103513926
  sensor_noise: 1.2145388576069653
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
    magnitude: 0.016697937479766327
    onset: 0.5
    duration: 1.3463559006310395
    rise: 0.3323021819308101
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-9
  object:
    shape: triangular_prism
    mass: 0.3345127594991678
    friction: 0.8801775313334975
  sensor_noise: 1.0456982206872745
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
    magnitude: 0.014727517839447514
    onset: 0.5
    duration: 0.8276608920094358
    rise: 0.21792999150542106
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-10
  object:
    shape: triangular_prism
    mass: 0.16910383615448926
    friction: 1.0176938623309943
  sensor_noise: 0.5201597224724849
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
    magnitude: 0.01654461202789002
    onset: 0.5
    duration: 1.1106163540454297
    rise: 0.31120388074619415
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-11
  object:
    shape: triangular_prism
    mass: 0.09259023893786208
    friction: 1.2656225298654658
  sensor_noise: 0.8037339670646684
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
    magnitude: 0.030605873597530642
    onset: 0.5
    duration: 1.3561169445965633
    rise: 0.5782169717857388
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-12
  object:
    shape: triangular_prism
    mass: 0.23007875727642374
    friction: 1.3371751446308795
  sensor_noise: 1.1627439668886197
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
    magnitude: 0.037686468393168394
    onset: 0.5
    duration: 1.7508508609478204
    rise: 0.5766924306677468
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-13
  object:
    shape: triangular_prism
    mass: 0.19688383625458866
    friction: 0.6200345335839819
  sensor_noise: 0.7172985198775199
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
    magnitude: 0.03272936716851529
    onset: 0.5
    duration: 1.5844117822068102
    rise: 0.415957553902504
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-14
  object:
    shape: triangular_prism
    mass: 0.3737907701007655
    friction: 1.054728984430954
  sensor_noise: 1.0840610991179949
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
    magnitude: 0.01611275467943421
    onset: 0.5
    duration: 1.1076454567031784
    rise: 0.3862319232483702
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-15
  object:
    shape: triangular_prism
    mass: 0.2121698439624256
    friction: 1.161167003572558
  sensor_noise: 0.661379716025264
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
    magnitude: 0.033285475020860524
    onset: 0.5
    duration: 1.5531956514309444
    rise: 0.420098662913002
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-16
  object:
    shape: triangular_prism
    mass: 0.1710871404751744
    friction: 1.246102552341764
  sensor_noise: 0.8960287258552297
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
    magnitude: 0.022480957298463847
    onset: 0.5
    duration: 1.4120205042903236
    rise: 0.4529598349117867
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-17
  object:
    shape: triangular_prism
    mass: 0.3556764751548002
    friction: 1.4718802535420688
  sensor_noise: 1.0806180154248592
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
    magnitude: 0.03172863146581077
    onset: 0.5
    duration: 1.0336245792975127
    rise: 0.4125451475391805
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-18
  object:
    shape: triangular_prism
    mass: 0.18694071833071074
    friction: 1.1644874375162795
  sensor_noise: 1.0949945495940439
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
    magnitude: 0.019465260312731915
    onset: 0.5
    duration: 1.2103810928517373
    rise: 0.27276680050047564
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-19
  object:
    shape: triangular_prism
    mass: 0.33185482549089973
    friction: 1.2798314077451347
  sensor_noise: 1.1270678487502745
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
    magnitude: 0.036807841713279735
    onset: 0.5
    duration: 1.2420201737266083
    rise: 0.50881052835664
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-20
  object:
    shape: triangular_prism
    mass: 0.2607649757009876
    friction: 0.8440465113017542
  sensor_noise: 0.9686207455789637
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
    magnitude: 0.01659329258449314
    onset: 0.5
    duration: 1.5035322715191723
    rise: 0.38189318447131126
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-21
  object:
    shape: triangular_prism
    mass: 0.26665389173269766
    friction: 1.0080718458268703
  sensor_noise: 0.8335549100586968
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
    magnitude: 0.03661057204902987
    onset: 0.5
    duration: 1.5195461671884825
    rise: 0.5702933968945378
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-22
  object:
    shape: triangular_prism
    mass: 0.07947702884223097
    friction: 0.5807936900882014
  sensor_noise: 0.9435695148731679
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
    magnitude: 0.029683222224433703
    onset: 0.5
    duration: 1.1813605969054772
    rise: 0.5232982498792185
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-twist-23
  object:
    shape: triangular_prism
    mass: 0.20166761109522252
    friction: 0.8360444971611954
  sensor_noise: 1.0438092452479326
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
    magnitude: 0.02389974717534244
    onset: 0.5
    duration: 1.5318836115868026
    rise: 0.38745617289471734
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: triangular_prism-bump-0
  object:
    shape: triangular_prism
    mass: 0.09094247463029376
    friction: 1.3907149553555014
  sensor_noise: 1.016360946795721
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
    magnitude: 7.23403327422826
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
    mass: 0.37159575864715755
    friction: 0.5092112015480996
  sensor_noise: 1.7500819836054795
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
    magnitude: 8.580722988058515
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
    mass: 0.05539222763261092
    friction: 0.9514332902754924
  sensor_noise: 1.6881447271426588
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
    magnitude: 3.5203797190914368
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
    mass: 0.2611060920108163
    friction: 1.2591738520189006
  sensor_noise: 0.6795683233281484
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
    magnitude: 6.087214831727142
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
    mass: 0.41853150780437
    friction: 1.2260798979873941
  sensor_noise: 1.1415546061876398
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
    magnitude: 7.82488732479323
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
    mass: 0.11468002834798434
    friction: 0.771677459446689
  sensor_noise: 0.8961844312898113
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
    magnitude: 9.576696757631673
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
    mass: 0.2991390460794236
    friction: 1.3945668591016083
  sensor_noise: 1.3530853517320844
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
    magnitude: 5.699310357946729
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
    mass: 0.09086530702525511
    friction: 0.9850708408454965
  sensor_noise: 0.5816108594676952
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
    magnitude: 4.917818570003717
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
    mass: 0.37745129811030187
    friction: 0.8692671889383936
  sensor_noise: 0.9693709345975592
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
    magnitude: 9.938173375884192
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
    mass: 0.3088835397943082
    friction: 0.560193088613406
  sensor_noise: 0.6378133185973214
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
    magnitude: 3.778567914240489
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
    mass: 0.24473715282309877
    friction: 0.5684028581446047
  sensor_noise: 1.5054434714769513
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
    magnitude: 6.013558492774083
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
    mass: 0.11663670113852065
    friction: 0.6427868307156401
  sensor_noise: 1.380230419318073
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
    magnitude: 6.032793415161102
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
    mass: 0.46858471508038674
    friction: 0.5152784676082138
  sensor_noise: 0.8684148719677864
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
    magnitude: 3.312566307229042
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
    mass: 0.052377912034008656
    friction: 1.1449249834955733
  sensor_noise: 1.7876951461992259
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
    magnitude: 6.9188611343315545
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
    mass: 0.47293737089735627
    friction: 1.3854424495959423
  sensor_noise: 1.3003102421912474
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
    magnitude: 7.285924519672633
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
    mass: 0.2638117151127546
    friction: 1.3029041625338618
  sensor_noise: 1.8874551083002018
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
    magnitude: 3.3017625693075257
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-16
  object:
    shape: triangular_prism
    mass: 0.34489451668461096
    friction: 0.9648418521889737
  sensor_noise: 1.2152753042553097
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
    magnitude: 5.548910649769443
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-17
  object:
    shape: triangular_prism
    mass: 0.4874218359060147
    friction: 0.5275229527400858
  sensor_noise: 1.1189800737419124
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
    magnitude: 5.701579503484815
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-18
  object:
    shape: triangular_prism
    mass: 0.13756580628452325
    friction: 1.346628742876335
  sensor_noise: 1.979919687736655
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
    magnitude: 6.407650685330177
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-19
  object:
    shape: triangular_prism
    mass: 0.30523891837373207
    friction: 0.9029631289082434
  sensor_noise: 1.715419404345875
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
    magnitude: 3.7543030698956286
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-20
  object:
    shape: triangular_prism
    mass: 0.4665477107589431
    friction: 0.9809326477098719
  sensor_noise: 1.8997094938247856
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
    magnitude: 4.066966822569121
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-21
  object:
    shape: triangular_prism
    mass: 0.21801185112180343
    friction: 1.02668181781804
  sensor_noise: 1.9146878148089057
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
    magnitude: 8.56578620633819
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-22
  object:
    shape: triangular_prism
    mass: 0.4365844663695365
    friction: 1.4319852784016778
  sensor_noise: 0.6472384293746026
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
    magnitude: 9.311132036538469
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: triangular_prism-bump-23
  object:
    shape: triangular_prism
    mass: 0.4129528386272294
    friction: 1.0263360883522692
  sensor_noise: 1.8157583489917213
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
    magnitude: 6.251613528205465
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
    mass: 0.3922557658649375
    friction: 0.7417793333170667
  sensor_noise: 1.1610166026053486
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
    magnitude: 6.98470659744941
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 10.494920764671424
    tremor: 0.04135851860567157
    rate: 9.786558664749094
  label: back
  faults: []
- name: triangular_prism-insist-1
  object:
    shape: triangular_prism
    mass: 0.3173869250848928
    friction: 1.370080788601619
  sensor_noise: 0.549526047584336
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
    magnitude: 6.983816198491564
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 11.194679584688977
    tremor: 0.04667512804063043
    rate: 9.265515028507632
  label: back
  faults: []
- name: triangular_prism-insist-2
  object:
    shape: triangular_prism
    mass: 0.16660784937241344
    friction: 1.1784360852655642
  sensor_noise: 0.8432561150049938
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
    magnitude: 5.300070178291981
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 1.243100440468119
    tremor: 0.0593302021810457
    rate: 4.346362694836586
  label: back
  faults: []
- name: triangular_prism-insist-3
  object:
    shape: triangular_prism
    mass: 0.07827938811575995
    friction: 1.422641276310941
  sensor_noise: 0.6776500872478926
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
    magnitude: 6.91169277605214
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 1.5371833004884805
    tremor: 0.008402942182730308
    rate: 9.610044550008933
  label: back
  faults: []
- name: triangular_prism-insist-4
  object:
    shape: triangular_prism
    mass: 0.46345202359496085
    friction: 1.1087909897892239
  sensor_noise: 0.8807817707089164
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
    magnitude: 6.18036778978005
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.616635706962236
    tremor: 0.049536621960591345
    rate: 4.977612575086361
  label: back
  faults: []
- name: triangular_prism-insist-5
  object:
    shape: triangular_prism
    mass: 0.3840832082208385
    friction: 0.5373130119632851
  sensor_noise: 1.7182145225135366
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
    magnitude: 4.453245512612056
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 13.068863045826426
    tremor: 0.03309707657158368
    rate: 6.4925937465302965
  label: back
  faults: []
- name: triangular_prism-insist-6
  object:
    shape: triangular_prism
    mass: 0.2633374695363244
    friction: 1.0940878551700846
  sensor_noise: 1.9284167582214535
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
    magnitude: 4.978542009171111
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 4.301469022796933
    tremor: 0.05068306420186309
    rate: 6.068960369471463
  label: back
  faults: []
- name: triangular_prism-insist-7
  object:
    shape: triangular_prism
    mass: 0.24890045153590468
    friction: 0.931552560956455
  sensor_noise: 1.0565415580899749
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
    magnitude: 7.007896444385699
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 5.2298903868394415
    tremor: 0.05173002041800623
    rate: 2.404779312113262
  label: back
  faults: []
- name: triangular_prism-insist-8
  object:
    shape: triangular_prism
    mass: 0.1844319507097742
    friction: 0.8349639887440125
  sensor_noise: 1.99322057263521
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
    magnitude: 5.801102565240691
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 13.026140721872949
    tremor: 0.03454191601116114
    rate: 7.431793320829496
  label: back
  faults: []
- name: triangular_prism-insist-9
  object:
    shape: triangular_prism
    mass: 0.200350536391033
    friction: 0.7921737890159292
  sensor_noise: 1.1455531337226244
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
    magnitude: 6.168614873605501
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 15.792046589327239
    tremor: 0.018344956722489467
    rate: 8.71790737252342
  label: back
  faults: []
- name: triangular_prism-insist-10
  object:
    shape: triangular_prism
    mass: 0.09714366763203144
    friction: 0.5601207675549578
  sensor_noise: 1.987419176891614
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
    magnitude: 7.781716226309705
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 6.710361356753651
    tremor: 0.04164618393685302
    rate: 9.975802099943188
  label: back
  faults: []
- name: triangular_prism-insist-11
  object:
    shape: triangular_prism
    mass: 0.27615008733826035
    friction: 1.31001231622911
  sensor_noise: 1.9845728865904504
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
    magnitude: 7.484465565330018
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 13.451032444692101
    tremor: 0.04182347865611826
    rate: 7.601384913075847
  label: back
  faults: []
- name: triangular_prism-insist-12
  object:
    shape: triangular_prism
    mass: 0.05013019047144113
    friction: 0.8398284298250446
  sensor_noise: 0.9077606713361268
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
    magnitude: 6.465612731943322
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 11.73642860287842
    tremor: 0.033922043280021415
    rate: 6.054271122303812
  label: back
  faults: []
- name: triangular_prism-insist-13
  object:
    shape: triangular_prism
    mass: 0.09450133857566442
    friction: 0.5322036758797316
  sensor_noise: 1.7476595853352301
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
    magnitude: 6.073358112720456
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 5.686520243506363
    tremor: 0.0018739333389843793
    rate: 5.222000194554312
  label: back
  faults: []
- name: triangular_prism-insist-14
  object:
    shape: triangular_prism
    mass: 0.33437522752572907
    friction: 0.6030075806274613
  sensor_noise: 0.6949862533965706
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
    magnitude: 6.095175866684854
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 16.5041633201781
    tremor: 0.028455045049472192
    rate: 5.431851857763598
  label: back
  faults: []
- name: triangular_prism-insist-15
  object:
    shape: triangular_prism
    mass: 0.18192528828643362
    friction: 1.1590314080694166
  sensor_noise: 1.479202543174051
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
    magnitude: 5.514762539631772
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 13.220725189247577
    tremor: 0.01444358739501035
    rate: 8.070715182742028
  label: back
  faults: []
- name: triangular_prism-insist-16
  object:
    shape: triangular_prism
    mass: 0.3810360120532728
    friction: 1.0122921117983528
  sensor_noise: 1.7192383358722496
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
    magnitude: 6.321933357333576
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.06321819859287814
    tremor: 0.06017292972215551
    rate: 6.485539972380329
  label: back
  faults: []
- name: triangular_prism-insist-17
  object:
    shape: triangular_prism
    mass: 0.270786052968022
    friction: 1.0149734627838443
  sensor_noise: 1.5713250022934222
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
    magnitude: 5.427981784076829
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 4.987199855815991
    tremor: 0.040636785451854875
    rate: 8.906754380822711
  label: back
  faults: []
- name: triangular_prism-insist-18
  object:
    shape: triangular_prism
    mass: 0.42220312557855066
    friction: 1.3277837965128505
  sensor_noise: 1.9597105813112747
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
    magnitude: 4.744673788308408
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 3.6109472612293647
    tremor: 0.003282823056905464
    rate: 3.6113703087800424
  label: back
  faults: []
- name: triangular_prism-insist-19
  object:
    shape: triangular_prism
    mass: 0.3973131000151912
    friction: 0.7747115956945748
  sensor_noise: 1.3906069198354634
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
    magnitude: 5.256855045998716
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 6.764270860018147
    tremor: 0.03922857187977404
    rate: 4.511787828324434
  label: back
  faults: []
- name: triangular_prism-insist-20
  object:
    shape: triangular_prism
    mass: 0.14039226774931046
    friction: 1.3952789803776016
  sensor_noise: 0.6607491737118978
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
    magnitude: 5.1507055794481005
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 10.801234397125498
    tremor: 0.0654900041398765
    rate: 7.651623879821258
  label: back
  faults: []
- name: triangular_prism-insist-21
  object:
    shape: triangular_prism
    mass: 0.2740843069889492
    friction: 0.944046471144886
  sensor_noise: 1.090394967608496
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
    magnitude: 4.419764577852237
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 4.438319610874453
    tremor: 0.03691124703467558
    rate: 9.250540821035507
  label: back
  faults: []
- name: triangular_prism-insist-22
  object:
    shape: triangular_prism
    mass: 0.08505941551141938
    friction: 0.8171518885060997
  sensor_noise: 0.7899133517620962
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
    magnitude: 5.515700928324865
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 12.644423463930698
    tremor: 0.07170161538036644
    rate: 2.8103918396064715
  label: back
  faults: []
- name: triangular_prism-insist-23
  object:
    shape: triangular_prism
    mass: 0.18366007104647014
    friction: 0.843856385701294
  sensor_noise: 0.5414862919858743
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
    magnitude: 5.013125948564526
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 14.714442329758457
    tremor: 0.01200084349245941
    rate: 7.094690897495754
  label: back
  faults: []
- name: triangular_prism-approach-0
  object:
    shape: triangular_prism
    mass: 0.46221307683843604
    friction: 1.2199071163919686
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.3013288097930418
    displacement:
    - 0.2314638841689981
    - 0.2787127512544146
    - 0.46877570768724647
    turn_deg:
    - -2.2586791250819394
    - -18.30145933528897
    - -20.28617213862819
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.4571525120588293
    onset: 2.047414156612916
    duration: 1.1070314439656923
    rise: 0.3001410599404855
    off_axis_deg: 17.96870388892428
    tremor: 0.03944776164953328
  label: approach
  faults: []
- name: triangular_prism-approach-1
  object:
    shape: triangular_prism
    mass: 0.44145391912847265
    friction: 0.5719826536315861
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2795730541410437
    displacement:
    - 0.2365950864375284
    - -0.3310394734231359
    - 0.31080339473486196
    turn_deg:
    - 1.2879726629643087
    - -22.966492567562025
    - -38.266894554019245
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.9293059818856593
    onset: 2.587003998180479
    duration: 1.3006228600408543
    rise: 0.35024955429265014
    off_axis_deg: 10.235678976328517
    tremor: 0.05270392172091841
  label: approach
  faults: []
- name: triangular_prism-approach-2
  object:
    shape: triangular_prism
    mass: 0.12691233604616203
    friction: 0.8138927938573582
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0574011923728224
    displacement:
    - 0.28629632196779436
    - 0.0907875388678701
    - -0.3288750992813693
    turn_deg:
    - 11.004066842527616
    - 7.500331934167593
    - 89.92968557124698
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.9886778555061626
    duration: 1.6611984544556524
    rise: 0.46583995112356374
    off_axis_deg: 4.204945494273069
    tremor: 0.07521718517574477
  label: approach
  faults: []
- name: triangular_prism-approach-3
  object:
    shape: triangular_prism
    mass: 0.13354316090372026
    friction: 0.6916051121666745
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2037577545446088
    displacement:
    - 0.23972427563764134
    - -0.19235294385039473
    - 0.36300305861021415
    turn_deg:
    - -0.5880206092871121
    - -1.6454421306257432
    - -61.04646828697382
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.863638886094984
    onset: 1.9114727282318529
    duration: 1.1692342669741695
    rise: 0.35717577534444367
    off_axis_deg: 19.843721698913306
    tremor: 0.012147077883549517
  label: approach
  faults: []
- name: triangular_prism-approach-4
  object:
    shape: triangular_prism
    mass: 0.3000135957128868
    friction: 0.6980598018903391
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9716341773547921
    displacement:
    - -0.12126360040316876
    - 0.3644559407805813
    - -0.14152213283757611
    turn_deg:
    - -4.033919019313716
    - 10.903340719585113
    - -60.54817186786286
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.593927319291871
    onset: 1.9487717750628153
    duration: 2.1250641774870305
    rise: 0.7569810404466717
    off_axis_deg: 7.607950890388526
    tremor: 0.052917578131823365
  label: approach
  faults: []
- name: triangular_prism-approach-5
  object:
    shape: triangular_prism
    mass: 0.47614054152228563
    friction: 0.7872690970915533
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1236180426715756
    displacement:
    - -0.0509159838756522
    - 0.5594232532847939
    - 0.11782483020867165
    turn_deg:
    - -1.8576541057579028
    - -8.3697079337468
    - -41.03594421584356
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.166010122564439
    onset: 2.112702289855661
    duration: 1.604047810825799
    rise: 0.5157314186294455
    off_axis_deg: 4.197059371151795
    tremor: 0.031089672325300875
  label: approach
  faults: []
- name: triangular_prism-approach-6
  object:
    shape: triangular_prism
    mass: 0.15752587028268944
    friction: 0.5076445144233115
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.6118321223366199
    displacement:
    - -0.21583550232967913
    - -0.09144599770829277
    - -0.08465614768726085
    turn_deg:
    - 6.367723838603691
    - -18.776708143497064
    - 62.44067385733587
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.74696871206714
    onset: 2.0646649658524465
    duration: 1.4497798321256308
    rise: 0.403482938086173
    off_axis_deg: 9.226310571941443
    tremor: 0.025539316558792918
  label: approach
  faults: []
- name: triangular_prism-approach-7
  object:
    shape: triangular_prism
    mass: 0.16711428612091328
    friction: 0.8332536372797245
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8439436336145895
    displacement:
    - -0.35211087165332894
    - 0.020885936598336
    - -0.2717182031882569
    turn_deg:
    - 14.00546877181662
    - -17.17516091660223
    - -27.197718466717973
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.4339016479561972
    onset: 2.301244697558327
    duration: 2.006797035353226
    rise: 0.6935141490341122
    off_axis_deg: 1.939461686157653
    tremor: 0.063510214364132
  label: approach
  faults: []
- name: triangular_prism-approach-8
  object:
    shape: triangular_prism
    mass: 0.06937932554593947
    friction: 1.0176731595801396
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.114009028384475
    displacement:
    - 0.3066698051977576
    - -0.396334908011593
    - -0.14351085118952642
    turn_deg:
    - -23.974201234797853
    - 17.662399560983584
    - -25.72761898308815
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.15351576327529
    duration: 2.281579125623866
    rise: 0.7896994100356451
    off_axis_deg: 14.089373440859372
    tremor: 0.0711965591566821
  label: approach
  faults: []
- name: triangular_prism-approach-9
  object:
    shape: triangular_prism
    mass: 0.12895586397708514
    friction: 1.3555025913587189
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0278035114702424
    displacement:
    - -0.11359961449941681
    - -0.3495889457794672
    - 0.14137044768764243
    turn_deg:
    - 22.895487538878417
    - 6.677962079844451
    - 13.226334375970083
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.5454395244982928
    duration: 1.7795932867280824
    rise: 0.4368255487670262
    off_axis_deg: 15.49195633311675
    tremor: 0.05654326134211536
  label: approach
  faults: []
- name: triangular_prism-approach-10
  object:
    shape: triangular_prism
    mass: 0.07472569024457956
    friction: 0.874211575930232
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9598824449900009
    displacement:
    - 0.1506217696601791
    - 0.29396765968560623
    - 0.31180067999072614
    turn_deg:
    - -17.929469129382834
    - 4.618053370758694
    - -43.51417820567853
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.2652125236783722
    onset: 1.9498154889193744
    duration: 1.418947157276305
    rise: 0.38470936597598937
    off_axis_deg: 0.9863464838843794
    tremor: 0.006796843876262173
  label: approach
  faults: []
- name: triangular_prism-approach-11
  object:
    shape: triangular_prism
    mass: 0.31941668223517333
    friction: 1.1070840525297911
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2177368488254852
    displacement:
    - 0.15228983913962454
    - 0.15353318126136253
    - 0.517681807783354
    turn_deg:
    - -4.155453971751166
    - 4.845676450696396
    - -9.201518520872739
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.266661403931664
    onset: 2.512699145567167
    duration: 2.1408844011285684
    rise: 0.6821972408037962
    off_axis_deg: 12.980485018308286
    tremor: 0.07880880043520277
  label: approach
  faults: []
- name: triangular_prism-approach-12
  object:
    shape: triangular_prism
    mass: 0.27824674120199455
    friction: 0.6288647722997919
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0036584788057872
    displacement:
    - 0.3468280986452736
    - 0.020796160710785157
    - 0.011180966778344896
    turn_deg:
    - 5.417940680467413
    - -20.57643360673792
    - -11.136249722816004
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.873126676648313
    duration: 1.5819775641598173
    rise: 0.3366655179748971
    off_axis_deg: 5.414308028557513
    tremor: 0.009458877022289291
  label: approach
  faults: []
- name: triangular_prism-approach-13
  object:
    shape: triangular_prism
    mass: 0.08614321722035279
    friction: 1.3974298428272744
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8921364993038681
    displacement:
    - 0.1542516103881243
    - -0.40510032899455173
    - 0.33440698238530797
    turn_deg:
    - 7.7633705045299095
    - 6.999515264985344
    - 61.21143777297195
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.478106989240116
    onset: 2.286564245875406
    duration: 1.7852960164442448
    rise: 0.4619105668168456
    off_axis_deg: 5.290764358761222
    tremor: 0.014962548145716905
  label: approach
  faults: []
- name: triangular_prism-approach-14
  object:
    shape: triangular_prism
    mass: 0.13246415976654335
    friction: 0.974485158742733
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7950386161707927
    displacement:
    - 0.06136494037777598
    - -0.13114900050479308
    - 0.16738141486847188
    turn_deg:
    - 8.38333748061741
    - 3.3432838237059888
    - -70.28907682844444
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.59290347447431
    onset: 1.94726918708977
    duration: 1.7310412697578577
    rise: 0.7736020837454853
    off_axis_deg: 7.093331642105706
    tremor: 0.022986028485416456
  label: approach
  faults: []
- name: triangular_prism-approach-15
  object:
    shape: triangular_prism
    mass: 0.42034767577652254
    friction: 1.3024631626090408
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8932200697347239
    displacement:
    - -0.08380722728397647
    - 0.3161368222948076
    - -0.11217874011640792
    turn_deg:
    - -21.097888559801575
    - -15.910723397153598
    - 63.02146704269043
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.846142981456476
    duration: 1.7376672407926184
    rise: 0.400604120090315
    off_axis_deg: 12.133157492939263
    tremor: 0.06910256384968881
  label: approach
  faults: []
- name: triangular_prism-approach-16
  object:
    shape: triangular_prism
    mass: 0.2178948724142219
    friction: 0.5977737787201661
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8531630005134303
    displacement:
    - -0.34382933145186206
    - 0.25667432997167644
    - 0.012050164880844177
    turn_deg:
    - 17.03403462462207
    - -2.3382261440118137
    - -51.751236433228975
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.3822195860751707
    onset: 1.8951826806751904
    duration: 1.4884195101112054
    rise: 0.2634344619884386
    off_axis_deg: 12.026335771158031
    tremor: 0.04710392637166185
  label: approach
  faults: []
- name: triangular_prism-approach-17
  object:
    shape: triangular_prism
    mass: 0.21344549119823664
    friction: 0.8908541457709763
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.992959274975164
    displacement:
    - -0.06887213350731942
    - -0.05149692121369633
    - -0.308100770439699
    turn_deg:
    - 1.6249853728650276
    - 2.875090132696655
    - 13.020161336957557
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.633306503797835
    onset: 1.9736208314538972
    duration: 1.575432689679533
    rise: 0.375055201125547
    off_axis_deg: 15.307903478647427
    tremor: 0.02831934838283109
  label: approach
  faults: []
- name: triangular_prism-approach-18
  object:
    shape: triangular_prism
    mass: 0.48994770240935664
    friction: 0.7496605820860605
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8818113756632966
    displacement:
    - 0.2872425494334916
    - -0.29110305374688644
    - 0.2835465785041222
    turn_deg:
    - -11.330213437407789
    - 19.07481985055807
    - 9.540402690561578
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.6855904536793473
    duration: 1.8188656947171582
    rise: 0.690851733065988
    off_axis_deg: 17.249512516234276
    tremor: 0.03557340253558174
  label: approach
  faults: []
- name: triangular_prism-approach-19
  object:
    shape: triangular_prism
    mass: 0.35621946638479246
    friction: 0.7542921203239139
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2776048335847947
    displacement:
    - 0.44443941225754313
    - 0.2611541746209234
    - -0.11877011416941839
    turn_deg:
    - 16.956661129924033
    - -13.875881662434447
    - 68.75471759408762
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.737676797383116
    onset: 2.1765018921435617
    duration: 1.3199804477629695
    rise: 0.40137099913388485
    off_axis_deg: 4.606210223934304
    tremor: 0.012118939622864594
  label: approach
  faults: []
- name: triangular_prism-approach-20
  object:
    shape: triangular_prism
    mass: 0.14112898586162761
    friction: 0.8751726308568415
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1630917181484004
    displacement:
    - 0.4010098108686317
    - 0.28177444430354165
    - -0.0894472859100096
    turn_deg:
    - 19.562817182576076
    - 13.969539167936633
    - -12.319804810742141
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.4498540304078276
    onset: 1.8007354231364947
    duration: 1.716697019263335
    rise: 0.7324446812530343
    off_axis_deg: 7.273611688236814
    tremor: 0.00778348494636087
  label: approach
  faults: []
- name: triangular_prism-approach-21
  object:
    shape: triangular_prism
    mass: 0.12959967220317592
    friction: 1.3133407027317152
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0311712960933193
    displacement:
    - 0.03443451444178531
    - -0.36962845735613775
    - -0.15987591660664607
    turn_deg:
    - -7.714103789327392
    - -10.925953175511738
    - -62.8728873302165
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.6519640948049426
    onset: 2.5181585563304556
    duration: 1.7905795180060564
    rise: 0.4883287884167379
    off_axis_deg: 11.058347228311618
    tremor: 0.0761703824976687
  label: approach
  faults: []
- name: triangular_prism-approach-22
  object:
    shape: triangular_prism
    mass: 0.050511655065314846
    friction: 1.020470638534475
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8406535157545908
    displacement:
    - -0.1749301076440667
    - 0.25565975735564406
    - -0.0006938453964407557
    turn_deg:
    - -22.741039571220593
    - -1.391800340828035
    - -63.620202714634615
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.1998190273428464
    onset: 1.8301225936426002
    duration: 1.9968574455440578
    rise: 0.6908830489766851
    off_axis_deg: 13.17014873856479
    tremor: 0.05119261560103437
  label: approach
  faults: []
- name: triangular_prism-approach-23
  object:
    shape: triangular_prism
    mass: 0.15673489159638837
    friction: 0.6869518895930472
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9440300214653619
    displacement:
    - -0.490224556361063
    - 0.08777032428432306
    - -0.26624593498260174
    turn_deg:
    - -2.5749726757856193
    - 18.057383286647113
    - 29.186989814700425
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.610989510236738
    onset: 1.639388559217588
    duration: 1.6652426130001803
    rise: 0.49778534277256076
    off_axis_deg: 6.744473292823061
    tremor: 0.016867310675447646
  label: approach
  faults: []
- name: triangular_prism-sequence-front-up
  object:
    shape: triangular_prism
    mass: 0.286147459192329
    friction: 0.7501950698356277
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
    magnitude: 4.4352374945379704
    onset: 0.5
    duration: 1.8875769260614068
    rise: 0.634110198801132
    off_axis_deg: 16.80945616693881
    tremor: 0.05216111010849379
  - kind: pull
    direction: up
    magnitude: 2.170989853620607
    onset: 3.187576926061407
    duration: 1.468625753397919
    rise: 0.2522414837090121
    off_axis_deg: 0.2024565827800351
    tremor: 0.021318035347238126
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.456202679459326
    duration: 1.5409497335731344
    rise: 0.21896232407822167
    off_axis_deg: 8.791348362927646
    tremor: 0.07570093574665267
  label: sequence
  faults: []
- name: triangular_prism-sequence-front-down
  object:
    shape: triangular_prism
    mass: 0.38333283525582057
    friction: 1.3645777398348904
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
    magnitude: 4.441012082304354
    onset: 0.5
    duration: 2.0353981690691683
    rise: 0.6763138300287184
    off_axis_deg: 0.8981777371603794
    tremor: 0.006943502229385112
  - kind: pull
    direction: down
    magnitude: 2.132643026676442
    onset: 3.335398169069168
    duration: 1.3621004951602909
    rise: 0.33193018872311597
    off_axis_deg: 15.241783835252987
    tremor: 0.07435384825956083
  - kind: pull
    direction: back
    magnitude: 4.434495935600744
    onset: 5.497498664229458
    duration: 1.191742563351007
    rise: 0.38406860774810664
    off_axis_deg: 5.623766354804022
    tremor: 0.05475791457627638
  label: sequence
  faults: []
- name: triangular_prism-sequence-front-twist
  object:
    shape: triangular_prism
    mass: 0.4827799341947282
    friction: 0.8214867137830139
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
    magnitude: 1.9259098280507088
    onset: 0.5
    duration: 1.5244803055514597
    rise: 0.3282782123210949
    off_axis_deg: 9.261884847475192
    tremor: 0.006190430142947463
  - kind: torque
    axis: pitch
    magnitude: 0.03937624314327015
    onset: 2.82448030555146
    duration: 1.2480812092033151
    rise: 0.5861007312630676
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.6275370967664946
    onset: 4.872561514754775
    duration: 1.4874067050780004
    rise: 0.5089265498199202
    off_axis_deg: 4.898560008671742
    tremor: 0.010753200742028363
  label: sequence
  faults: []
- name: triangular_prism-sequence-front-bump
  object:
    shape: triangular_prism
    mass: 0.39593960726610655
    friction: 0.7533796139734616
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
    magnitude: 1.515983135029872
    onset: 0.5
    duration: 1.9859032520159146
    rise: 0.6950920123505635
    off_axis_deg: 1.366614250892162
    tremor: 0.06391996101725225
  - kind: impulse
    direction: right
    magnitude: 3.063201310750785
    onset: 3.285903252015914
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.12994462977371
    onset: 4.105903252015914
    duration: 1.4883386112614474
    rise: 0.395452988290989
    off_axis_deg: 19.22105013568324
    tremor: 0.049355248442719164
  label: sequence
  faults: []
- name: triangular_prism-sequence-up-front
  object:
    shape: triangular_prism
    mass: 0.22835698298186335
    friction: 0.8274452506424305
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
    magnitude: 2.5927242062962024
    onset: 0.5
    duration: 1.8097169778653472
    rise: 0.643523299108857
    off_axis_deg: 2.7068829277580786
    tremor: 0.04554547837003798
  - kind: pull
    direction: front
    magnitude: 3.7904991367295393
    onset: 3.1097169778653475
    duration: 1.6355597982194208
    rise: 0.595198687576618
    off_axis_deg: 17.691349513615794
    tremor: 0.071034935614568
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.545276776084768
    duration: 1.739055430074712
    rise: 0.536636051176894
    off_axis_deg: 15.968089750100646
    tremor: 0.03774464490943992
  label: sequence
  faults: []
- name: triangular_prism-sequence-up-down
  object:
    shape: triangular_prism
    mass: 0.36013422336534895
    friction: 0.6443282605330833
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
    magnitude: 4.366213956890606
    onset: 0.5
    duration: 1.2925669281031649
    rise: 0.201323271667232
    off_axis_deg: 2.7584701671670664
    tremor: 0.02552567537844067
  - kind: pull
    direction: down
    magnitude: 2.529281240343184
    onset: 2.5925669281031647
    duration: 1.4497265091606641
    rise: 0.5680668663426061
    off_axis_deg: 14.585975534898818
    tremor: 0.060381575557770926
  - kind: pull
    direction: back
    magnitude: 2.535157860683866
    onset: 4.842293437263828
    duration: 1.8086720466894004
    rise: 0.3963693791508853
    off_axis_deg: 12.273897712870136
    tremor: 0.031292428267602174
  label: sequence
  faults: []
- name: triangular_prism-sequence-up-twist
  object:
    shape: triangular_prism
    mass: 0.49225659022533197
    friction: 1.005345478015431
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
    magnitude: 3.7593765565463064
    onset: 0.5
    duration: 1.6233354202142523
    rise: 0.737845593120664
    off_axis_deg: 1.7013866951911871
    tremor: 0.008340222437876311
  - kind: torque
    axis: roll
    magnitude: 0.028930711804932938
    onset: 2.9233354202142525
    duration: 1.2966316675958691
    rise: 0.5901382663434958
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.3226522380469916
    onset: 5.019967087810121
    duration: 1.7440584880364134
    rise: 0.40149732748952144
    off_axis_deg: 11.5904835882628
    tremor: 0.07737931023737515
  label: sequence
  faults: []
- name: triangular_prism-sequence-up-bump
  object:
    shape: triangular_prism
    mass: 0.08012875344486774
    friction: 0.8092879205842614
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
    magnitude: 3.7943940778344265
    onset: 0.5
    duration: 1.851800815097368
    rise: 0.7540313891119015
    off_axis_deg: 10.37496970132699
    tremor: 0.004270265691868209
  - kind: impulse
    direction: right
    magnitude: 5.423053397374009
    onset: 3.151800815097368
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.249897361813115
    onset: 3.9718008150973683
    duration: 1.7623597435823046
    rise: 0.7609413409074539
    off_axis_deg: 12.373627964276908
    tremor: 0.06062982387254086
  label: sequence
  faults: []
- name: triangular_prism-sequence-down-front
  object:
    shape: triangular_prism
    mass: 0.4478333045631631
    friction: 1.1601760971781383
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
    magnitude: 1.9733649183906947
    onset: 0.5
    duration: 1.7969282963082787
    rise: 0.488625425459222
    off_axis_deg: 12.163646946489973
    tremor: 0.0733589610447596
  - kind: pull
    direction: front
    magnitude: 1.9259907348470722
    onset: 3.0969282963082785
    duration: 1.9097072059339992
    rise: 0.5381133414930669
    off_axis_deg: 10.53659886311621
    tremor: 0.03876073784566952
  - kind: pull
    direction: back
    magnitude: 3.376293818848686
    onset: 5.806635502242277
    duration: 1.2925525656975867
    rise: 0.3152083213814008
    off_axis_deg: 14.416719054092372
    tremor: 0.04935256762238078
  label: sequence
  faults: []
- name: triangular_prism-sequence-down-up
  object:
    shape: triangular_prism
    mass: 0.1499344005051002
    friction: 0.7586415391463305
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
    magnitude: 3.641449642563087
    onset: 0.5
    duration: 2.2082562565226356
    rise: 0.7440062630574291
    off_axis_deg: 8.93152972421031
    tremor: 0.04526992990715952
  - kind: pull
    direction: up
    magnitude: 4.454086319512275
    onset: 3.5082562565226354
    duration: 1.8393597279598661
    rise: 0.48786249941636023
    off_axis_deg: 13.142684811548719
    tremor: 0.06365231343227769
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 6.147615984482502
    duration: 1.8873890489797822
    rise: 0.4955817466577374
    off_axis_deg: 8.623280152530635
    tremor: 0.005696185014167599
  label: sequence
  faults: []
- name: triangular_prism-sequence-down-twist
  object:
    shape: triangular_prism
    mass: 0.49661509744840243
    friction: 1.485036740920934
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
    magnitude: 3.7219491899456116
    onset: 0.5
    duration: 1.5945841132820442
    rise: 0.4989028663812658
    off_axis_deg: 9.455838229541222
    tremor: 0.027005039662371912
  - kind: torque
    axis: -roll
    magnitude: 0.012736148353256205
    onset: 2.8945841132820442
    duration: 1.037516774358587
    rise: 0.4187296741426284
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.732100887640631
    duration: 1.5111472311332306
    rise: 0.6748328852973575
    off_axis_deg: 12.822598742424153
    tremor: 0.0074954910051686155
  label: sequence
  faults: []
- name: triangular_prism-sequence-down-bump
  object:
    shape: triangular_prism
    mass: 0.15547106052059234
    friction: 1.1015867983868324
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
    magnitude: 4.241368355306844
    onset: 0.5
    duration: 1.7072830318962897
    rise: 0.36937501155882996
    off_axis_deg: 10.093343677437051
    tremor: 0.0400509600340148
  - kind: impulse
    direction: front
    magnitude: 7.813650744053778
    onset: 3.0072830318962893
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.8272830318962896
    duration: 1.9197998166783692
    rise: 0.45811878288989755
    off_axis_deg: 4.242901667371406
    tremor: 0.060153973254196816
  label: sequence
  faults: []
- name: triangular_prism-sequence-twist-front
  object:
    shape: triangular_prism
    mass: 0.29836719014152147
    friction: 0.7568860110857724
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
    magnitude: 0.021719048096633352
    onset: 0.5
    duration: 1.0625401468239515
    rise: 0.41726714790387287
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 1.6591177945579667
    onset: 2.3625401468239513
    duration: 2.104352958168686
    rise: 0.6709261868732914
    off_axis_deg: 16.23646565447841
    tremor: 0.008718614128808762
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.266893104992637
    duration: 1.5772938548196453
    rise: 0.5630807275076578
    off_axis_deg: 11.278443614667466
    tremor: 0.052272657191341144
  label: sequence
  faults: []
- name: triangular_prism-sequence-twist-up
  object:
    shape: triangular_prism
    mass: 0.12718136429951485
    friction: 0.5510234705332142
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
    magnitude: 0.025627186049595338
    onset: 0.5
    duration: 1.2662802886342446
    rise: 0.2773350623397673
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 1.089796059391655
    onset: 2.5662802886342444
    duration: 1.1584397837318745
    rise: 0.3050374150376695
    off_axis_deg: 3.1784219317922147
    tremor: 0.0018371586532121321
  - kind: pull
    direction: back
    magnitude: 4.538101884107327
    onset: 4.524720072366119
    duration: 2.0193192029424836
    rise: 0.7488154868785484
    off_axis_deg: 4.692266332159294
    tremor: 0.07597871842914308
  label: sequence
  faults: []
- name: triangular_prism-sequence-twist-down
  object:
    shape: triangular_prism
    mass: 0.4750641050058293
    friction: 1.4310709422867562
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
    magnitude: 0.011853387523992455
    onset: 0.5
    duration: 1.3116493316135607
    rise: 0.42976511555812474
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 4.9298600499683065
    onset: 2.6116493316135605
    duration: 1.686417823900165
    rise: 0.5664973678997324
    off_axis_deg: 8.362608207916955
    tremor: 0.0037622284629008984
  - kind: pull
    direction: back
    magnitude: 2.2613742386207814
    onset: 5.098067155513726
    duration: 1.4633637298255482
    rise: 0.45324281805999134
    off_axis_deg: 6.971178614800193
    tremor: 0.013981032906272119
  label: sequence
  faults: []
- name: triangular_prism-sequence-twist-bump
  object:
    shape: triangular_prism
    mass: 0.15883303369327553
    friction: 0.6877690815767277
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
    magnitude: 0.038631122049117936
    onset: 0.5
    duration: 1.5551581750349694
    rise: 0.4806438989714361
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: impulse
    direction: down
    magnitude: 8.36662155216328
    onset: 2.855158175034969
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.6751581750349693
    duration: 1.5865651308692033
    rise: 0.35959995158954994
    off_axis_deg: 5.6984791046731225
    tremor: 0.03608029969820252
  label: sequence
  faults: []
- name: triangular_prism-sequence-bump-front
  object:
    shape: triangular_prism
    mass: 0.16074062490019025
    friction: 0.6393927082340765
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
    magnitude: 8.56798348491157
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 4.903693809327217
    onset: 1.32
    duration: 1.6080230807338043
    rise: 0.4992574374750934
    off_axis_deg: 11.935584158570121
    tremor: 0.06337561135097877
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.728023080733804
    duration: 1.502338444650854
    rise: 0.4043250986343361
    off_axis_deg: 13.044626657599235
    tremor: 0.03237719655779891
  label: sequence
  faults: []
- name: triangular_prism-sequence-bump-up
  object:
    shape: triangular_prism
    mass: 0.3881646093390129
    friction: 0.97244538642097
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
    magnitude: 5.74667727141593
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 2.6352423006147205
    onset: 1.32
    duration: 1.639019078844238
    rise: 0.7314954694169005
    off_axis_deg: 0.7242576492564434
    tremor: 0.06406829719336286
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.759019078844238
    duration: 1.5124825912518336
    rise: 0.20990090401106587
    off_axis_deg: 3.867747172785474
    tremor: 0.06275712144420184
  label: sequence
  faults: []
- name: triangular_prism-sequence-bump-down
  object:
    shape: triangular_prism
    mass: 0.1598757773713153
    friction: 1.2110419708803812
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
    magnitude: 5.210829188632113
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 1.1416561545048265
    onset: 1.32
    duration: 2.097171838356269
    rise: 0.6233220119883098
    off_axis_deg: 7.366242983165621
    tremor: 0.05806124851640443
  - kind: pull
    direction: back
    magnitude: 4.203101278286447
    onset: 4.217171838356269
    duration: 2.1034581984829632
    rise: 0.6422286368274077
    off_axis_deg: 15.582548291584125
    tremor: 0.036722576447172015
  label: sequence
  faults: []
- name: triangular_prism-sequence-bump-twist
  object:
    shape: triangular_prism
    mass: 0.1018951632010903
    friction: 0.9773609771634193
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
    magnitude: 8.549845371872543
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: torque
    axis: -yaw
    magnitude: 0.03775028054096093
    onset: 1.32
    duration: 1.136539015368328
    rise: 0.31245235923252496
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.256539015368328
    duration: 2.2925775309571446
    rise: 0.7990872624215422
    off_axis_deg: 1.0062006189300199
    tremor: 0.07814473033513224
  label: sequence
  faults: []
- name: sphere-back-0
  object:
    shape: sphere
    mass: 0.3075020190929787
    friction: 1.0145901197873994
  sensor_noise: 1.6968347330509759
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
    magnitude: 4.572397921674957
    onset: 0.5
    duration: 1.6750716890196329
    rise: 0.5642625270752903
    off_axis_deg: 17.15183230207629
    tremor: 0.036110199962309374
  label: back
  faults: []
- name: sphere-back-1
  object:
    shape: sphere
    mass: 0.2107155093293484
    friction: 1.1339853636008486
  sensor_noise: 1.6713911235444752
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
    magnitude: 1.7156122342243836
    onset: 0.5
    duration: 1.4418926765233642
    rise: 0.22380845846069264
    off_axis_deg: 5.086855633916468
    tremor: 0.03804850488582397
  label: back
  faults: []
- name: sphere-back-2
  object:
    shape: sphere
    mass: 0.455221871411198
    friction: 1.285317638575442
  sensor_noise: 0.6354492334101105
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
    magnitude: 4.252147966531681
    onset: 0.5
    duration: 1.8147717122222802
    rise: 0.6049549957280538
    off_axis_deg: 4.600709130020142
    tremor: 0.026279349211810937
  label: back
  faults: []
- name: sphere-back-3
  object:
    shape: sphere
    mass: 0.4723994846221784
    friction: 1.3069891987889313
  sensor_noise: 1.415594600070412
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
    magnitude: 3.1879600825071717
    onset: 0.5
    duration: 1.367191640497063
    rise: 0.21921913673300952
    off_axis_deg: 4.77324246160684
    tremor: 0.05653669065294412
  label: back
  faults: []
- name: sphere-back-4
  object:
    shape: sphere
    mass: 0.14589177860337826
    friction: 1.3153616754389228
  sensor_noise: 1.0244173849081508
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
    magnitude: 2.8619241094650953
    onset: 0.5
    duration: 1.877983280168957
    rise: 0.4874883070598212
    off_axis_deg: 5.324481949468243
    tremor: 0.02025072359960224
  label: back
  faults: []
- name: sphere-back-5
  object:
    shape: sphere
    mass: 0.34839017438128395
    friction: 0.8280577890680347
  sensor_noise: 1.9205174713476885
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
    magnitude: 1.1592755125678211
    onset: 0.5
    duration: 1.864776917980755
    rise: 0.685215818941429
    off_axis_deg: 16.048000691408696
    tremor: 0.009712642783822752
  label: back
  faults: []
- name: sphere-back-6
  object:
    shape: sphere
    mass: 0.28535292408523927
    friction: 0.8483383220900247
  sensor_noise: 0.7822732399804411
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
    magnitude: 4.5703296500389285
    onset: 0.5
    duration: 1.9028332746317458
    rise: 0.6613403162678964
    off_axis_deg: 0.20319987388756955
    tremor: 0.04312485152543113
  label: back
  faults: []
- name: sphere-back-7
  object:
    shape: sphere
    mass: 0.22737952376697673
    friction: 1.1568606851561416
  sensor_noise: 0.8345895077149554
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
    magnitude: 1.2247474541663763
    onset: 0.5
    duration: 1.7119041678720044
    rise: 0.23780385732599102
    off_axis_deg: 15.223973600553355
    tremor: 0.035053668953383736
  label: back
  faults: []
- name: sphere-back-8
  object:
    shape: sphere
    mass: 0.30824780525339773
    friction: 1.026263681224813
  sensor_noise: 1.530554501175503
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
    magnitude: 4.556160662345888
    onset: 0.5
    duration: 1.2889486099518415
    rise: 0.2363075474441207
    off_axis_deg: 3.4497608115884915
    tremor: 0.013638846098640469
  label: back
  faults: []
- name: sphere-back-9
  object:
    shape: sphere
    mass: 0.12714115494280362
    friction: 1.0929128203124159
  sensor_noise: 1.9026729066335109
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
    magnitude: 4.772836317780879
    onset: 0.5
    duration: 1.7098787431319513
    rise: 0.5296749311043567
    off_axis_deg: 11.149148254747498
    tremor: 0.00911142314993378
  label: back
  faults: []
- name: sphere-back-10
  object:
    shape: sphere
    mass: 0.1427717414172242
    friction: 1.3078225965316792
  sensor_noise: 0.736478442897384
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
    magnitude: 1.2640578678723453
    onset: 0.5
    duration: 1.7384487366385741
    rise: 0.7312150197014655
    off_axis_deg: 16.131431259027956
    tremor: 0.050293408012980025
  label: back
  faults: []
- name: sphere-back-11
  object:
    shape: sphere
    mass: 0.18859800071949429
    friction: 0.5076660125906765
  sensor_noise: 1.021414811844245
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
    magnitude: 1.8374710329870898
    onset: 0.5
    duration: 1.5662746027964936
    rise: 0.6302403556719771
    off_axis_deg: 13.749329242053452
    tremor: 0.049865448950450406
  label: back
  faults: []
- name: sphere-back-12
  object:
    shape: sphere
    mass: 0.2889773421779885
    friction: 1.4778445129443167
  sensor_noise: 1.7409742030203654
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
    magnitude: 3.110664204509739
    onset: 0.5
    duration: 1.9138451922546227
    rise: 0.5360417156712628
    off_axis_deg: 11.09007167816767
    tremor: 0.07841825619595698
  label: back
  faults: []
- name: sphere-back-13
  object:
    shape: sphere
    mass: 0.23484352708772438
    friction: 0.9866834005900195
  sensor_noise: 1.9826208551236568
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
    magnitude: 3.1074871370126096
    onset: 0.5
    duration: 1.905923754156855
    rise: 0.5737467404158829
    off_axis_deg: 0.3275209188251793
    tremor: 0.017039662126369395
  label: back
  faults: []
- name: sphere-back-14
  object:
    shape: sphere
    mass: 0.2573364460518396
    friction: 1.0139788019705365
  sensor_noise: 0.649853698300143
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
    magnitude: 2.125583926458501
    onset: 0.5
    duration: 1.6030143731116357
    rise: 0.46472996684304607
    off_axis_deg: 18.500500728886713
    tremor: 0.0669940242603507
  label: back
  faults: []
- name: sphere-back-15
  object:
    shape: sphere
    mass: 0.49310997666974354
    friction: 0.5771632931499596
  sensor_noise: 0.9681896755206423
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
    magnitude: 4.872310014964409
    onset: 0.5
    duration: 1.8734535582209502
    rise: 0.5298059375053741
    off_axis_deg: 10.552539154281991
    tremor: 0.025258236478221372
  label: back
  faults: []
- name: sphere-back-16
  object:
    shape: sphere
    mass: 0.13299799514642988
    friction: 1.4418069207250903
  sensor_noise: 1.131890062745458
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
    magnitude: 1.6678691681892777
    onset: 0.5
    duration: 1.4188808420429875
    rise: 0.4413287595544379
    off_axis_deg: 3.096824051429079
    tremor: 0.0037838044749007693
  label: back
  faults: []
- name: sphere-back-17
  object:
    shape: sphere
    mass: 0.1454586222494822
    friction: 1.0839500093621584
  sensor_noise: 1.3604601337517697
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
    magnitude: 3.4428806475255347
    onset: 0.5
    duration: 1.6706632194459967
    rise: 0.3264982409224356
    off_axis_deg: 19.95152878427075
    tremor: 0.031004901972059688
  label: back
  faults: []
- name: sphere-back-18
  object:
    shape: sphere
    mass: 0.11510391245866622
    friction: 1.2050349846920008
  sensor_noise: 0.8286490038638881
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
    magnitude: 1.283215633670629
    onset: 0.5
    duration: 1.4905829820258845
    rise: 0.4584815823332625
    off_axis_deg: 14.623013319372156
    tremor: 0.07052921805972895
  label: back
  faults: []
- name: sphere-back-19
  object:
    shape: sphere
    mass: 0.4361714725224442
    friction: 0.9998624836750588
  sensor_noise: 0.5788911113491606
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
    magnitude: 1.036903608316225
    onset: 0.5
    duration: 1.7753041089065624
    rise: 0.7517035433147816
    off_axis_deg: 4.4292563641560285
    tremor: 0.06195436350008565
  label: back
  faults: []
- name: sphere-back-20
  object:
    shape: sphere
    mass: 0.165480372562307
    friction: 0.5884884596261757
  sensor_noise: 1.9958578339133854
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
    magnitude: 1.1952164203328577
    onset: 0.5
    duration: 1.9505842757258922
    rise: 0.7379962951173533
    off_axis_deg: 9.219791919225326
    tremor: 0.07052199741066302
  label: back
  faults: []
- name: sphere-back-21
  object:
    shape: sphere
    mass: 0.12667490532785786
    friction: 0.655905175140946
  sensor_noise: 1.4916839421508952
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
    magnitude: 1.593954830376374
    onset: 0.5
    duration: 1.20209365641738
    rise: 0.24747042070578545
    off_axis_deg: 7.9681580878998215
    tremor: 0.00384099789892975
  label: back
  faults: []
- name: sphere-back-22
  object:
    shape: sphere
    mass: 0.42023973642508167
    friction: 0.6781856292863647
  sensor_noise: 1.3139014034155125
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
    magnitude: 3.6336839037687203
    onset: 0.5
    duration: 1.5494045271081476
    rise: 0.5696732234803301
    off_axis_deg: 18.45160197327347
    tremor: 0.021630734359582276
  label: back
  faults: []
- name: sphere-back-23
  object:
    shape: sphere
    mass: 0.05229080500713342
    friction: 1.3205436920456646
  sensor_noise: 0.6719548333766572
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
    magnitude: 3.744284816157421
    onset: 0.5
    duration: 1.1656992463204783
    rise: 0.23318079832907246
    off_axis_deg: 3.9427392460891797
    tremor: 0.05564398965617969
  label: back
  faults: []
- name: sphere-front-0
  object:
    shape: sphere
    mass: 0.33297061092550057
    friction: 1.3322677600576203
  sensor_noise: 1.6469136900891985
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
    magnitude: 4.035052686432148
    onset: 0.5
    duration: 1.2454601225675
    rise: 0.3064327951759122
    off_axis_deg: 10.781348224481347
    tremor: 0.023459825658674927
  label: front
  faults: []
- name: sphere-front-1
  object:
    shape: sphere
    mass: 0.47123974280120945
    friction: 1.3094268460340197
  sensor_noise: 0.6313482936238748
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
    magnitude: 1.9167175523535045
    onset: 0.5
    duration: 1.6733507215749102
    rise: 0.5341417060091619
    off_axis_deg: 14.928040044667236
    tremor: 0.0380990845857604
  label: front
  faults: []
- name: sphere-front-2
  object:
    shape: sphere
    mass: 0.43012997843233836
    friction: 0.577734917994328
  sensor_noise: 1.305808937979853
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
    magnitude: 4.865201980644752
    onset: 0.5
    duration: 1.9847565290164204
    rise: 0.6201066327523383
    off_axis_deg: 3.6313294401334417
    tremor: 0.04590400773119111
  label: front
  faults: []
- name: sphere-front-3
  object:
    shape: sphere
    mass: 0.07495669951995029
    friction: 0.5410932722686004
  sensor_noise: 1.3432809602757088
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
    magnitude: 4.600983018130231
    onset: 0.5
    duration: 1.7590922366713793
    rise: 0.5517111361747978
    off_axis_deg: 11.762836834538355
    tremor: 0.029402441672602714
  label: front
  faults: []
- name: sphere-front-4
  object:
    shape: sphere
    mass: 0.15783357818386895
    friction: 0.7886536132598743
  sensor_noise: 0.9255038466623127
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
    magnitude: 4.803488859626623
    onset: 0.5
    duration: 1.8090890148145053
    rise: 0.6143946199783455
    off_axis_deg: 13.863333428887374
    tremor: 0.06591216814832478
  label: front
  faults: []
- name: sphere-front-5
  object:
    shape: sphere
    mass: 0.20372131321269
    friction: 1.3282664837299953
  sensor_noise: 1.5725997681269752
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
    magnitude: 1.7610650322892978
    onset: 0.5
    duration: 1.0767284550702987
    rise: 0.23721416742019438
    off_axis_deg: 13.854829783792315
    tremor: 0.042237150384880844
  label: front
  faults: []
- name: sphere-front-6
  object:
    shape: sphere
    mass: 0.2944381887290292
    friction: 0.722702795929657
  sensor_noise: 0.545787877479954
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
    magnitude: 3.7013327040882995
    onset: 0.5
    duration: 1.6070141559599374
    rise: 0.30690639138321524
    off_axis_deg: 7.540742936775365
    tremor: 0.05005568201804137
  label: front
  faults: []
- name: sphere-front-7
  object:
    shape: sphere
    mass: 0.47874764756685545
    friction: 1.2236961479761568
  sensor_noise: 1.0656092739972527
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
    magnitude: 3.591280795055222
    onset: 0.5
    duration: 1.4239413599949433
    rise: 0.27401239547126954
    off_axis_deg: 17.730077955888298
    tremor: 0.05762703403108519
  label: front
  faults: []
- name: sphere-front-8
  object:
    shape: sphere
    mass: 0.4524506952118387
    friction: 0.7423034159804095
  sensor_noise: 1.9791709044758192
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
    magnitude: 4.178168558174896
    onset: 0.5
    duration: 1.6826751164819929
    rise: 0.24062292876884306
    off_axis_deg: 0.5643981115767982
    tremor: 0.06416001804679577
  label: front
  faults: []
- name: sphere-front-9
  object:
    shape: sphere
    mass: 0.19471299910579898
    friction: 1.4923477417811832
  sensor_noise: 1.540746176430269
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
    magnitude: 2.3383129241831178
    onset: 0.5
    duration: 1.6324409680159229
    rise: 0.27018477092530885
    off_axis_deg: 7.488436388214539
    tremor: 0.0221492367469701
  label: front
  faults: []
- name: sphere-front-10
  object:
    shape: sphere
    mass: 0.4256280617236523
    friction: 1.1536165338252518
  sensor_noise: 0.9251773398675407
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
    magnitude: 3.3737731652947884
    onset: 0.5
    duration: 2.0245642840995353
    rise: 0.6054263958160613
    off_axis_deg: 3.367010876938883
    tremor: 0.011834290104545958
  label: front
  faults: []
- name: sphere-front-11
  object:
    shape: sphere
    mass: 0.4026084570649272
    friction: 1.4550512482698608
  sensor_noise: 0.600502391454699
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
    magnitude: 2.1626720690193943
    onset: 0.5
    duration: 2.027391460051689
    rise: 0.5523145587010201
    off_axis_deg: 8.648012169624346
    tremor: 0.012662415119072845
  label: front
  faults: []
- name: sphere-front-12
  object:
    shape: sphere
    mass: 0.40791249901193627
    friction: 1.3362637925564291
  sensor_noise: 1.5059354268182203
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
    magnitude: 1.9950589287800793
    onset: 0.5
    duration: 1.62854058644393
    rise: 0.3097042195620968
    off_axis_deg: 14.245985691612784
    tremor: 0.056926762670099204
  label: front
  faults: []
- name: sphere-front-13
  object:
    shape: sphere
    mass: 0.4086950953137435
    friction: 1.2041631879607149
  sensor_noise: 1.4622216110045623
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
    magnitude: 1.2740656077145402
    onset: 0.5
    duration: 1.305726307400421
    rise: 0.2615878396963077
    off_axis_deg: 16.54863391549953
    tremor: 0.025428027079780088
  label: front
  faults: []
- name: sphere-front-14
  object:
    shape: sphere
    mass: 0.41663936094186943
    friction: 0.5469032933835576
  sensor_noise: 0.5585097680746149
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
    magnitude: 1.1084998082256279
    onset: 0.5
    duration: 1.564234249177209
    rise: 0.4561610785271708
    off_axis_deg: 6.144622281215694
    tremor: 0.062141758368723404
  label: front
  faults: []
- name: sphere-front-15
  object:
    shape: sphere
    mass: 0.32356891276574945
    friction: 1.24309455533893
  sensor_noise: 1.7297009975709876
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
    magnitude: 3.947101350654656
    onset: 0.5
    duration: 1.4801480091091492
    rise: 0.25086755377621395
    off_axis_deg: 15.887027225903603
    tremor: 0.005567115404614036
  label: front
  faults: []
- name: sphere-front-16
  object:
    shape: sphere
    mass: 0.15282246401131827
    friction: 0.5785631601095408
  sensor_noise: 0.6101714782825547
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
    magnitude: 2.5035200481496585
    onset: 0.5
    duration: 2.1212817841057117
    rise: 0.7710402904876366
    off_axis_deg: 9.221307409027109
    tremor: 0.004112397222809587
  label: front
  faults: []
- name: sphere-front-17
  object:
    shape: sphere
    mass: 0.48611454836297413
    friction: 1.4463158835898102
  sensor_noise: 0.5185262508491435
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
    magnitude: 2.4843941598086934
    onset: 0.5
    duration: 1.6829634082227045
    rise: 0.7610797831852745
    off_axis_deg: 15.330892875031854
    tremor: 0.040255815800833664
  label: front
  faults: []
- name: sphere-front-18
  object:
    shape: sphere
    mass: 0.4322948182442957
    friction: 0.9757635005518136
  sensor_noise: 1.5142097978111526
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
    magnitude: 2.4810019633221843
    onset: 0.5
    duration: 1.505237653487944
    rise: 0.6726603725380209
    off_axis_deg: 15.554486627825455
    tremor: 0.0006401556668515074
  label: front
  faults: []
- name: sphere-front-19
  object:
    shape: sphere
    mass: 0.12279250109096804
    friction: 0.8837476221138955
  sensor_noise: 1.654940031348318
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
    magnitude: 2.2324985911561623
    onset: 0.5
    duration: 1.3462359737494929
    rise: 0.49437275147586174
    off_axis_deg: 11.701628284994614
    tremor: 0.030222923548122626
  label: front
  faults: []
- name: sphere-front-20
  object:
    shape: sphere
    mass: 0.11830642080588538
    friction: 1.335144002309907
  sensor_noise: 0.7159985951273317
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
    magnitude: 3.3819248075530237
    onset: 0.5
    duration: 2.0059995778684767
    rise: 0.5515200387687493
    off_axis_deg: 14.522668485403232
    tremor: 0.028709846580140023
  label: front
  faults: []
- name: sphere-front-21
  object:
    shape: sphere
    mass: 0.16555641234169738
    friction: 0.5614550017923712
  sensor_noise: 0.665321226728014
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
    magnitude: 3.3227871376056095
    onset: 0.5
    duration: 1.2471747446464196
    rise: 0.3376218528643648
    off_axis_deg: 11.390985877639864
    tremor: 0.02317829535057155
  label: front
  faults: []
- name: sphere-front-22
  object:
    shape: sphere
    mass: 0.29339983265963937
    friction: 1.1582873879673026
  sensor_noise: 1.8557105635814308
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
    magnitude: 4.78650605352375
    onset: 0.5
    duration: 1.8515531379665542
    rise: 0.5467345239097632
    off_axis_deg: 8.34668291914474
    tremor: 0.0006452590717650342
  label: front
  faults: []
- name: sphere-front-23
  object:
    shape: sphere
    mass: 0.10400725098978095
    friction: 0.6091153185373458
  sensor_noise: 1.1418735828450803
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
    magnitude: 1.4531191359470501
    onset: 0.5
    duration: 1.4615299390160903
    rise: 0.46883938197437586
    off_axis_deg: 14.782352774267782
    tremor: 0.038338130660913045
  label: front
  faults: []
- name: sphere-up-0
  object:
    shape: sphere
    mass: 0.4329961944190732
    friction: 1.3570260744311424
  sensor_noise: 0.6640543662246214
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
    magnitude: 2.542577745724653
    onset: 0.5
    duration: 1.4250417677674219
    rise: 0.4270575444460748
    off_axis_deg: 14.28083711874242
    tremor: 0.037079455342221526
  label: up
  faults: []
- name: sphere-up-1
  object:
    shape: sphere
    mass: 0.43623276840724523
    friction: 1.1909709364596424
  sensor_noise: 1.4939495102274893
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
    magnitude: 2.535949331442213
    onset: 0.5
    duration: 1.7478695614940118
    rise: 0.43543440944703293
    off_axis_deg: 13.55654924902197
    tremor: 0.005543933180172402
  label: up
  faults: []
- name: sphere-up-2
  object:
    shape: sphere
    mass: 0.30939302397051577
    friction: 1.104172397894986
  sensor_noise: 0.9958780340422433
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
    magnitude: 3.704299777405149
    onset: 0.5
    duration: 1.6820901498895167
    rise: 0.40094487250068694
    off_axis_deg: 11.587120900371854
    tremor: 0.015459382159980386
  label: up
  faults: []
- name: sphere-up-3
  object:
    shape: sphere
    mass: 0.44488095940938627
    friction: 0.9041031810620823
  sensor_noise: 1.8965176454448949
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
    magnitude: 2.6803342545255213
    onset: 0.5
    duration: 1.6566055959922759
    rise: 0.7703015799662103
    off_axis_deg: 6.271833706615562
    tremor: 0.028254718582791282
  label: up
  faults: []
- name: sphere-up-4
  object:
    shape: sphere
    mass: 0.06797170507918422
    friction: 0.7140986368670975
  sensor_noise: 0.6911422028382552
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
    magnitude: 2.2089219668849474
    onset: 0.5
    duration: 1.6612768587239906
    rise: 0.5713551118541523
    off_axis_deg: 15.747411910434915
    tremor: 0.011733753923308346
  label: up
  faults: []
- name: sphere-up-5
  object:
    shape: sphere
    mass: 0.3642519788579125
    friction: 1.3123116881373411
  sensor_noise: 1.1654484351971268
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
    magnitude: 3.8823672983895565
    onset: 0.5
    duration: 1.8251038746071226
    rise: 0.5799079115910685
    off_axis_deg: 11.70055773561945
    tremor: 0.06993015887709843
  label: up
  faults: []
- name: sphere-up-6
  object:
    shape: sphere
    mass: 0.08974983446466653
    friction: 0.8884303778375603
  sensor_noise: 1.1822624355101838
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
    magnitude: 2.798194208853355
    onset: 0.5
    duration: 1.7971865278177768
    rise: 0.47043716075692354
    off_axis_deg: 3.5115726698913186
    tremor: 0.01695438930867037
  label: up
  faults: []
- name: sphere-up-7
  object:
    shape: sphere
    mass: 0.08806890176917932
    friction: 0.6030879975526535
  sensor_noise: 1.0189802294432022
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
    magnitude: 1.1194979341569389
    onset: 0.5
    duration: 1.5098647175653372
    rise: 0.3810859462338153
    off_axis_deg: 9.806184285161063
    tremor: 0.052483139590132906
  label: up
  faults: []
- name: sphere-up-8
  object:
    shape: sphere
    mass: 0.18078836128335707
    friction: 0.8462236663178728
  sensor_noise: 0.9852159041260695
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
    magnitude: 2.714401317621917
    onset: 0.5
    duration: 1.1055544332748932
    rise: 0.23991266795578586
    off_axis_deg: 8.95386867598344
    tremor: 0.018726788142917963
  label: up
  faults: []
- name: sphere-up-9
  object:
    shape: sphere
    mass: 0.17923616344085613
    friction: 0.865694649598889
  sensor_noise: 0.6045995019301058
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
    magnitude: 3.2998621086139126
    onset: 0.5
    duration: 1.7223459036324364
    rise: 0.5340227088390819
    off_axis_deg: 19.78788710507457
    tremor: 0.04132508925357004
  label: up
  faults: []
- name: sphere-up-10
  object:
    shape: sphere
    mass: 0.3857879891672446
    friction: 0.9932229586393077
  sensor_noise: 1.916725825176068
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
    magnitude: 1.3071650228805067
    onset: 0.5
    duration: 1.5476837310595513
    rise: 0.6900110773527314
    off_axis_deg: 13.729643552722948
    tremor: 0.06923803517794629
  label: up
  faults: []
- name: sphere-up-11
  object:
    shape: sphere
    mass: 0.055508535108981544
    friction: 0.5141120178775671
  sensor_noise: 1.1508737299488578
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
    magnitude: 1.9227297217887926
    onset: 0.5
    duration: 1.5652541645040379
    rise: 0.6099953495315872
    off_axis_deg: 2.1551986200199402
    tremor: 0.02664250544512087
  label: up
  faults: []
- name: sphere-up-12
  object:
    shape: sphere
    mass: 0.24041408904647255
    friction: 1.1634617161831966
  sensor_noise: 1.9314468276929764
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
    magnitude: 3.49983457080009
    onset: 0.5
    duration: 1.9128524708777743
    rise: 0.425756403987714
    off_axis_deg: 4.550289010488989
    tremor: 0.04844047884173297
  label: up
  faults: []
- name: sphere-up-13
  object:
    shape: sphere
    mass: 0.16074662146517305
    friction: 0.6016008603928678
  sensor_noise: 0.8122122443548208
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
    magnitude: 1.5412514083720672
    onset: 0.5
    duration: 1.3695129426250874
    rise: 0.3669336560568413
    off_axis_deg: 5.953126005957907
    tremor: 0.07558372943402422
  label: up
  faults: []
- name: sphere-up-14
  object:
    shape: sphere
    mass: 0.15938792583535366
    friction: 0.8207921519002921
  sensor_noise: 1.467930336614475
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
    magnitude: 1.495228521002661
    onset: 0.5
    duration: 1.4959575118780375
    rise: 0.614409247201823
    off_axis_deg: 11.941265101378987
    tremor: 0.07115489911675164
  label: up
  faults: []
- name: sphere-up-15
  object:
    shape: sphere
    mass: 0.4270018865594419
    friction: 0.7913384528736478
  sensor_noise: 0.5390729642442968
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
    magnitude: 2.3805023999044215
    onset: 0.5
    duration: 1.9326974974526991
    rise: 0.5989646011549751
    off_axis_deg: 11.537906119495245
    tremor: 0.017627123489468356
  label: up
  faults: []
- name: sphere-up-16
  object:
    shape: sphere
    mass: 0.10333166267071901
    friction: 0.8669596323780365
  sensor_noise: 0.9740642007868816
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
    magnitude: 2.427790326358476
    onset: 0.5
    duration: 1.6499826012655934
    rise: 0.26653332055868345
    off_axis_deg: 11.046128903711868
    tremor: 0.046548865178430446
  label: up
  faults: []
- name: sphere-up-17
  object:
    shape: sphere
    mass: 0.23676552816460406
    friction: 1.098959422965274
  sensor_noise: 0.7344946603472011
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
    magnitude: 2.7521736892125968
    onset: 0.5
    duration: 1.6692496315447567
    rise: 0.7472337228056567
    off_axis_deg: 13.149100329158617
    tremor: 0.03567642086044773
  label: up
  faults: []
- name: sphere-up-18
  object:
    shape: sphere
    mass: 0.20961029925020402
    friction: 1.0362475290411206
  sensor_noise: 0.7097973231798177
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
    magnitude: 1.1929703311403883
    onset: 0.5
    duration: 2.1465145087069772
    rise: 0.686297420244598
    off_axis_deg: 8.43845845939176
    tremor: 0.06612694886884345
  label: up
  faults: []
- name: sphere-up-19
  object:
    shape: sphere
    mass: 0.2162278027889189
    friction: 1.0629826020216822
  sensor_noise: 1.7457502365763988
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
    magnitude: 1.9261152824623893
    onset: 0.5
    duration: 1.5847036987497616
    rise: 0.4961286027937029
    off_axis_deg: 15.395474523299463
    tremor: 0.06845228728189545
  label: up
  faults: []
- name: sphere-up-20
  object:
    shape: sphere
    mass: 0.20724230161859142
    friction: 1.1202676953637094
  sensor_noise: 0.8389658665601325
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
    magnitude: 3.9153468353861327
    onset: 0.5
    duration: 1.6830201614425766
    rise: 0.6170515475320513
    off_axis_deg: 6.084324085358521
    tremor: 0.011023555040669883
  label: up
  faults: []
- name: sphere-up-21
  object:
    shape: sphere
    mass: 0.3491243272896412
    friction: 0.7701989633578897
  sensor_noise: 1.7039459868862439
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
    magnitude: 3.473071662049548
    onset: 0.5
    duration: 1.6497342681096532
    rise: 0.7988431992028173
    off_axis_deg: 3.0678699510994134
    tremor: 0.07063197588981526
  label: up
  faults: []
- name: sphere-up-22
  object:
    shape: sphere
    mass: 0.05693499347942954
    friction: 1.2709152042475087
  sensor_noise: 1.8128502739425716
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
    magnitude: 3.1350201752449416
    onset: 0.5
    duration: 1.8719031331771632
    rise: 0.44617620398567026
    off_axis_deg: 18.763221885887233
    tremor: 0.06886306943014307
  label: up
  faults: []
- name: sphere-up-23
  object:
    shape: sphere
    mass: 0.19720024089053778
    friction: 0.615266483356387
  sensor_noise: 1.6087487575870134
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
    magnitude: 2.9645662556596313
    onset: 0.5
    duration: 1.7487578681755234
    rise: 0.5305353064718288
    off_axis_deg: 19.743114071548614
    tremor: 0.01315562201729814
  label: up
  faults: []
- name: sphere-down-0
  object:
    shape: sphere
    mass: 0.22540385256390838
    friction: 0.5326043027404886
  sensor_noise: 0.9754767856048154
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
    magnitude: 4.087977369826726
    onset: 0.5
    duration: 1.6162390259753128
    rise: 0.25813963238888965
    off_axis_deg: 1.3727615410326055
    tremor: 0.044439061774513025
  label: down
  faults: []
- name: sphere-down-1
  object:
    shape: sphere
    mass: 0.06959060955036298
    friction: 1.4615912765934762
  sensor_noise: 1.4514770779394763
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
    magnitude: 4.336681658165244
    onset: 0.5
    duration: 1.7494467102626947
    rise: 0.5158558251943506
    off_axis_deg: 0.5262367803275825
    tremor: 0.07309711386238416
  label: down
  faults: []
- name: sphere-down-2
  object:
    shape: sphere
    mass: 0.07257425960410863
    friction: 0.7398140406002999
  sensor_noise: 1.6946734835957817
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
    magnitude: 2.643683804870285
    onset: 0.5
    duration: 1.1484372686213131
    rise: 0.2762850693503663
    off_axis_deg: 9.685591306182957
    tremor: 0.011271757788564641
  label: down
  faults: []
- name: sphere-down-3
  object:
    shape: sphere
    mass: 0.4938932569663395
    friction: 1.021397772203085
  sensor_noise: 0.9607234311735555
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
    magnitude: 3.6204117383379293
    onset: 0.5
    duration: 1.5982383023062456
    rise: 0.6651980681580139
    off_axis_deg: 19.744247437887424
    tremor: 0.011322365267633997
  label: down
  faults: []
- name: sphere-down-4
  object:
    shape: sphere
    mass: 0.09575120101700765
    friction: 0.7308061086745381
  sensor_noise: 0.599717280311615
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
    magnitude: 3.0819725865937952
    onset: 0.5
    duration: 1.7026146002297071
    rise: 0.7023142749886624
    off_axis_deg: 13.638913838852796
    tremor: 0.07094304224052189
  label: down
  faults: []
- name: sphere-down-5
  object:
    shape: sphere
    mass: 0.2763797657442468
    friction: 1.4286053279801592
  sensor_noise: 0.6405114810190782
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
    magnitude: 1.535950038930844
    onset: 0.5
    duration: 1.312033521640304
    rise: 0.21656060359787532
    off_axis_deg: 5.035448022050161
    tremor: 0.06354594469818008
  label: down
  faults: []
- name: sphere-down-6
  object:
    shape: sphere
    mass: 0.42376331146605917
    friction: 0.6755450860698928
  sensor_noise: 1.520813880333122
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
    magnitude: 4.6253605578490955
    onset: 0.5
    duration: 1.6455604140569688
    rise: 0.22946853734959244
    off_axis_deg: 5.724960365218936
    tremor: 0.07896782158212252
  label: down
  faults: []
- name: sphere-down-7
  object:
    shape: sphere
    mass: 0.10092008433731864
    friction: 1.2549354809010302
  sensor_noise: 1.0130521482239025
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
    magnitude: 4.657841572339768
    onset: 0.5
    duration: 1.3162269792669743
    rise: 0.23900848924970863
    off_axis_deg: 6.558750090912953
    tremor: 0.04794844523300399
  label: down
  faults: []
- name: sphere-down-8
  object:
    shape: sphere
    mass: 0.22829270282179093
    friction: 1.0575304494044446
  sensor_noise: 1.017694341876875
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
    magnitude: 3.846671355239317
    onset: 0.5
    duration: 1.752853651262205
    rise: 0.49068875485874314
    off_axis_deg: 14.848670623549543
    tremor: 0.07939688634262491
  label: down
  faults: []
- name: sphere-down-9
  object:
    shape: sphere
    mass: 0.21507073965041174
    friction: 0.7219259845938135
  sensor_noise: 1.280560611185276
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
    magnitude: 4.2452714072294615
    onset: 0.5
    duration: 1.2535984904401076
    rise: 0.2873721778880062
    off_axis_deg: 9.625961294684565
    tremor: 0.07518898687779689
  label: down
  faults: []
- name: sphere-down-10
  object:
    shape: sphere
    mass: 0.40716823797655033
    friction: 1.22944900253085
  sensor_noise: 0.6029886902251904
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
    magnitude: 3.2210357922281228
    onset: 0.5
    duration: 2.1961081299104857
    rise: 0.7755455568397336
    off_axis_deg: 0.940013753288933
    tremor: 0.059166527578771264
  label: down
  faults: []
- name: sphere-down-11
  object:
    shape: sphere
    mass: 0.13234728693714104
    friction: 1.0375107767683935
  sensor_noise: 0.6121407540814412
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
    magnitude: 4.234979455182601
    onset: 0.5
    duration: 1.6728175478376714
    rise: 0.5156849868295563
    off_axis_deg: 18.220220184050984
    tremor: 0.028612231146485947
  label: down
  faults: []
- name: sphere-down-12
  object:
    shape: sphere
    mass: 0.11139872068207068
    friction: 0.9965961633760054
  sensor_noise: 1.6975492711545919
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
    magnitude: 4.03760936624804
    onset: 0.5
    duration: 1.469886995678622
    rise: 0.2947085463182665
    off_axis_deg: 9.854636727582378
    tremor: 0.07122464692594992
  label: down
  faults: []
- name: sphere-down-13
  object:
    shape: sphere
    mass: 0.25455730388152287
    friction: 0.6517665751064207
  sensor_noise: 1.830089307888535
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
    magnitude: 4.713110761377287
    onset: 0.5
    duration: 2.1433139791570444
    rise: 0.6945493957182468
    off_axis_deg: 1.6821445117911882
    tremor: 0.0508963649065114
  label: down
  faults: []
- name: sphere-down-14
  object:
    shape: sphere
    mass: 0.3050087731772523
    friction: 1.1052499870231765
  sensor_noise: 0.9594537534236618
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
    magnitude: 1.4267091006313808
    onset: 0.5
    duration: 1.753095933950431
    rise: 0.7874967735215594
    off_axis_deg: 19.054961389828804
    tremor: 0.023261335078158342
  label: down
  faults: []
- name: sphere-down-15
  object:
    shape: sphere
    mass: 0.43889602635377883
    friction: 0.900392234923015
  sensor_noise: 1.6052065290014497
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
    magnitude: 1.9995309782989459
    onset: 0.5
    duration: 1.9567510546101112
    rise: 0.5423705986215634
    off_axis_deg: 17.989714074081373
    tremor: 0.06888286930195145
  label: down
  faults: []
- name: sphere-down-16
  object:
    shape: sphere
    mass: 0.449627136677636
    friction: 0.9831740949358819
  sensor_noise: 0.9503334349242023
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
    magnitude: 2.810215233535314
    onset: 0.5
    duration: 1.6626542801143345
    rise: 0.6443028302246454
    off_axis_deg: 2.4341739515112515
    tremor: 0.029338074001145555
  label: down
  faults: []
- name: sphere-down-17
  object:
    shape: sphere
    mass: 0.09432153340531965
    friction: 0.6499599845377695
  sensor_noise: 1.3560339721315082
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
    magnitude: 4.2550600688391675
    onset: 0.5
    duration: 1.5375566767137134
    rise: 0.35177748492309124
    off_axis_deg: 7.561881351210371
    tremor: 0.015074161674672695
  label: down
  faults: []
- name: sphere-down-18
  object:
    shape: sphere
    mass: 0.34810767114289903
    friction: 0.5313886481273797
  sensor_noise: 0.800656394283317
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
    magnitude: 1.170855944613733
    onset: 0.5
    duration: 1.4305171992372283
    rise: 0.40842936201294294
    off_axis_deg: 8.831438362110145
    tremor: 0.0016561480573000597
  label: down
  faults: []
- name: sphere-down-19
  object:
    shape: sphere
    mass: 0.06636303266301173
    friction: 1.1278910247848115
  sensor_noise: 0.6143363328937876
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
    magnitude: 1.7850320704054519
    onset: 0.5
    duration: 1.3651589078098612
    rise: 0.2991634638404027
    off_axis_deg: 1.1607131713396468
    tremor: 0.02368128732793135
  label: down
  faults: []
- name: sphere-down-20
  object:
    shape: sphere
    mass: 0.20572593238474635
    friction: 0.6562666598445931
  sensor_noise: 1.660530468845034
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
    magnitude: 4.082548843773423
    onset: 0.5
    duration: 1.7064159543617043
    rise: 0.5219199069930613
    off_axis_deg: 1.2912614990092175
    tremor: 0.060754389460584236
  label: down
  faults: []
- name: sphere-down-21
  object:
    shape: sphere
    mass: 0.41739952916101436
    friction: 0.9581527607123531
  sensor_noise: 0.7226230238369757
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
    magnitude: 3.3730354746885944
    onset: 0.5
    duration: 2.002138731285421
    rise: 0.7731840277270348
    off_axis_deg: 14.932036851385496
    tremor: 0.024362198205134675
  label: down
  faults: []
- name: sphere-down-22
  object:
    shape: sphere
    mass: 0.058615276755232516
    friction: 0.9100356003511149
  sensor_noise: 0.7868633213972205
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
    magnitude: 1.2863987535422106
    onset: 0.5
    duration: 1.8217117310183633
    rise: 0.4966909261174752
    off_axis_deg: 5.392583452081201
    tremor: 0.019954524062941008
  label: down
  faults: []
- name: sphere-down-23
  object:
    shape: sphere
    mass: 0.4208229367426437
    friction: 0.5379675513932256
  sensor_noise: 0.8062890553398616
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
    magnitude: 4.950113288591812
    onset: 0.5
    duration: 1.5421502206356186
    rise: 0.42440758241845883
    off_axis_deg: 15.430232175450257
    tremor: 0.04580077511429272
  label: down
  faults: []
- name: sphere-joint_grasp-0
  object:
    shape: sphere
    mass: 0.3156971507673259
    friction: 0.9783921944886451
  sensor_noise: 1.7718058057081896
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.14702832895144335
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07841602585899243
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-1
  object:
    shape: sphere
    mass: 0.1399362527196228
    friction: 1.2343506340956003
  sensor_noise: 1.9536479300621938
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.22056008782550493
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09961717101786448
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-2
  object:
    shape: sphere
    mass: 0.43326618178204596
    friction: 0.8889124992211518
  sensor_noise: 0.921097093234804
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.24289773147874555
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.055111079470287136
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-3
  object:
    shape: sphere
    mass: 0.12334603334273007
    friction: 0.7773568054694965
  sensor_noise: 0.535428118043729
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.38077031262532635
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08795299634431564
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-4
  object:
    shape: sphere
    mass: 0.40599525250655094
    friction: 1.4818161101046088
  sensor_noise: 1.5678218691284327
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.14645181003263677
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09794393838147304
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-5
  object:
    shape: sphere
    mass: 0.3495807240990572
    friction: 0.9635324008531116
  sensor_noise: 0.674449636207231
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4661861624652869
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06460823022060945
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-6
  object:
    shape: sphere
    mass: 0.41217738727338316
    friction: 0.6230417735218238
  sensor_noise: 1.7742436377415987
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.15056691439633815
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.032701233380664
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-7
  object:
    shape: sphere
    mass: 0.28335256186175195
    friction: 1.2867357622066664
  sensor_noise: 1.766103411585978
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.30134064622756007
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07178835883140491
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-8
  object:
    shape: sphere
    mass: 0.26764822742195804
    friction: 1.3834336261246247
  sensor_noise: 1.8853134567393885
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4883875239323364
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04214603863512202
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-9
  object:
    shape: sphere
    mass: 0.3643247806475034
    friction: 0.6772695579580661
  sensor_noise: 1.886669234560367
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1652401029665319
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08239430474340759
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-10
  object:
    shape: sphere
    mass: 0.12315328563029425
    friction: 0.6447090972849397
  sensor_noise: 1.75918533206589
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4256261590725142
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04936863617284425
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-11
  object:
    shape: sphere
    mass: 0.08127484380449768
    friction: 0.8045492465813127
  sensor_noise: 1.1379367858900196
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4005576390454677
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04525981612145098
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-12
  object:
    shape: sphere
    mass: 0.08234545344255582
    friction: 0.7307487675466651
  sensor_noise: 1.6767693418408198
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.29513332087696137
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08023585241052683
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-13
  object:
    shape: sphere
    mass: 0.2585712518349636
    friction: 0.8201172565814197
  sensor_noise: 0.7165914054707415
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.10419535175086253
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03790976202956212
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-14
  object:
    shape: sphere
    mass: 0.47797561503039326
    friction: 0.9254584040510199
  sensor_noise: 1.2381316442158996
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.42458588711035905
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.027421198179043333
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-15
  object:
    shape: sphere
    mass: 0.24871404537496028
    friction: 1.0031267283071097
  sensor_noise: 1.516410679981297
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3594784286265378
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.020952233911743987
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-16
  object:
    shape: sphere
    mass: 0.052716479198772474
    friction: 0.6719198240180903
  sensor_noise: 1.5210703953126807
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.26760470039927187
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09951961833422063
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-17
  object:
    shape: sphere
    mass: 0.13875116827026346
    friction: 1.1529641022845096
  sensor_noise: 1.5049349003905919
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.28555852965857215
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04913122736685713
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-18
  object:
    shape: sphere
    mass: 0.22835246743147647
    friction: 0.989061364287306
  sensor_noise: 0.701945930080032
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.2861916230164028
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.043107565017178315
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-19
  object:
    shape: sphere
    mass: 0.40062943833639986
    friction: 0.8954947419797764
  sensor_noise: 1.8683328556620087
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.1476472500376534
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06658184051645032
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-20
  object:
    shape: sphere
    mass: 0.17885115540472651
    friction: 0.6508059712649256
  sensor_noise: 1.8178054126946375
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.18465604103191513
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07476519504661171
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-21
  object:
    shape: sphere
    mass: 0.20695669691714713
    friction: 1.4746721556391473
  sensor_noise: 1.1320189638540903
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.4663842924475803
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0981293400431928
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-22
  object:
    shape: sphere
    mass: 0.15911533985757675
    friction: 0.8888184638114888
  sensor_noise: 0.6299573206600202
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.32278661348060905
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07327156191955006
  label: joint_grasp
  faults: []
- name: sphere-joint_grasp-23
  object:
    shape: sphere
    mass: 0.25981484044695435
    friction: 1.486236360979955
  sensor_noise: 1.0543691814836325
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  perturbations:
  - kind: hold
    magnitude: 0.3776773013137512
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08794809967950498
  label: joint_grasp
  faults: []
- name: sphere-twist-0
  object:
    shape: sphere
    mass: 0.2048897992765632
    friction: 0.7465648628113102
  sensor_noise: 0.5563459776154069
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
    magnitude: 0.012263057552780706
    onset: 0.5
    duration: 1.263982975300143
    rise: 0.5119446164129327
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-1
  object:
    shape: sphere
    mass: 0.4851527609737748
    friction: 1.2975475221378385
  sensor_noise: 0.5908917251659497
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
    magnitude: 0.01920333463016269
    onset: 0.5
    duration: 1.3748348956124823
    rise: 0.5166395405263423
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-2
  object:
    shape: sphere
    mass: 0.20216792730121097
    friction: 0.7256511158591405
  sensor_noise: 1.4153541205552773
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
    magnitude: 0.027261235246044353
    onset: 0.5
    duration: 1.2287119666788993
    rise: 0.2685639108119376
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-3
  object:
    shape: sphere
    mass: 0.16970713201109155
    friction: 1.0156587300850508
  sensor_noise: 1.771256013431929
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
    magnitude: 0.03521079067983519
    onset: 0.5
    duration: 1.0707301557797764
    rise: 0.30611190762268026
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-4
  object:
    shape: sphere
    mass: 0.3142553838912284
    friction: 1.4757903643650758
  sensor_noise: 0.6073636754131002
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
    magnitude: 0.023763833650701928
    onset: 0.5
    duration: 0.9148719521507483
    rise: 0.21369127690435905
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-5
  object:
    shape: sphere
    mass: 0.09090476277145293
    friction: 0.6841483589119578
  sensor_noise: 1.6381382735968888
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
    magnitude: 0.033925412186273714
    onset: 0.5
    duration: 1.0780500767321186
    rise: 0.3255729903646992
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-6
  object:
    shape: sphere
    mass: 0.2755381570126025
    friction: 0.8960148001432643
  sensor_noise: 1.0113299635991904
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
    magnitude: 0.026132089075402175
    onset: 0.5
    duration: 1.2710818066421945
    rise: 0.5425968728211736
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-7
  object:
    shape: sphere
    mass: 0.4084298530452525
    friction: 0.8873452934020676
  sensor_noise: 1.2893280596541516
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
    magnitude: 0.03753753952261219
    onset: 0.5
    duration: 1.6011524876664327
    rise: 0.5973065739156393
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-8
  object:
    shape: sphere
    mass: 0.29702955143951904
    friction: 1.432831315664542
  sensor_noise: 1.2158029575652254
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
    magnitude: 0.011664059829390751
    onset: 0.5
    duration: 1.301753933057779
    rise: 0.4746465386088984
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-9
  object:
    shape: sphere
    mass: 0.20843450652515938
    friction: 1.1182356337241561
  sensor_noise: 1.2489516429357728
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
    magnitude: 0.039591657806284264
    onset: 0.5
    duration: 1.5293923207312903
    rise: 0.34411370553305537
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-10
  object:
    shape: sphere
    mass: 0.18303937141143267
    friction: 0.5238859715045029
  sensor_noise: 1.19944175376504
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
    magnitude: 0.012542106181453527
    onset: 0.5
    duration: 1.348023385243466
    rise: 0.39387457083692734
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-11
  object:
    shape: sphere
    mass: 0.3602792191843639
    friction: 0.563009730752463
  sensor_noise: 1.2434693527887146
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
    magnitude: 0.01123588648312528
    onset: 0.5
    duration: 1.3603269873590274
    rise: 0.33948956996179575
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-12
  object:
    shape: sphere
    mass: 0.49416645768030365
    friction: 1.082943891370727
  sensor_noise: 1.9089210709624629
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
    magnitude: 0.01898152833326425
    onset: 0.5
    duration: 1.094892808161707
    rise: 0.3650587439138448
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-13
  object:
    shape: sphere
    mass: 0.2845326720820979
    friction: 1.0422085827655712
  sensor_noise: 0.5863129362564516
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
    magnitude: 0.029112813406828635
    onset: 0.5
    duration: 1.3835519776094376
    rise: 0.264878835313607
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-14
  object:
    shape: sphere
    mass: 0.11880315226779513
    friction: 1.0593099238389208
  sensor_noise: 0.9844982245181793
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
    magnitude: 0.03554284789339778
    onset: 0.5
    duration: 0.9851052201183298
    rise: 0.2682462944697098
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-15
  object:
    shape: sphere
    mass: 0.22277318152082443
    friction: 1.2125584023760454
  sensor_noise: 1.6973514242607495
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
    magnitude: 0.03445655758983417
    onset: 0.5
    duration: 1.2210216679285115
    rise: 0.5794757615351728
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-16
  object:
    shape: sphere
    mass: 0.4805976203238948
    friction: 0.6811406018120013
  sensor_noise: 1.4425941425812931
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
    magnitude: 0.03301803531082793
    onset: 0.5
    duration: 1.121619465109017
    rise: 0.3165243661687275
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-17
  object:
    shape: sphere
    mass: 0.4508083810704002
    friction: 1.025645657396845
  sensor_noise: 1.5687378661789682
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
    magnitude: 0.022239836099163517
    onset: 0.5
    duration: 0.8619167137767175
    rise: 0.22114115614802451
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-18
  object:
    shape: sphere
    mass: 0.08527958372289618
    friction: 0.6661038368017644
  sensor_noise: 1.9274500915900226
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
    magnitude: 0.01143837900741465
    onset: 0.5
    duration: 1.1156997076005228
    rise: 0.48677048158797925
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-19
  object:
    shape: sphere
    mass: 0.2245057996052559
    friction: 0.5709967283081703
  sensor_noise: 0.6580010225757995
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
    magnitude: 0.03362709980828056
    onset: 0.5
    duration: 1.0846472676453713
    rise: 0.23667209248176851
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-20
  object:
    shape: sphere
    mass: 0.3911243912353743
    friction: 0.8139487294860033
  sensor_noise: 0.8330791053143849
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
    magnitude: 0.020390760180092733
    onset: 0.5
    duration: 1.5951862871519589
    rise: 0.5104782069462241
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-21
  object:
    shape: sphere
    mass: 0.4770731244144315
    friction: 0.7927192602675794
  sensor_noise: 0.6021795053455865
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
    magnitude: 0.03389866916587178
    onset: 0.5
    duration: 1.2235326530114268
    rise: 0.44461275448279736
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-22
  object:
    shape: sphere
    mass: 0.16003722353200472
    friction: 0.9697785997274793
  sensor_noise: 1.8106331859423874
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
    magnitude: 0.02543262111187653
    onset: 0.5
    duration: 1.1781877335315318
    rise: 0.4241170852628248
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-twist-23
  object:
    shape: sphere
    mass: 0.11650521728531599
    friction: 1.462206379287288
  sensor_noise: 0.825137995296339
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
    magnitude: 0.014217549202989755
    onset: 0.5
    duration: 0.9535746653828774
    rise: 0.3350773793848884
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
  faults: []
- name: sphere-bump-0
  object:
    shape: sphere
    mass: 0.19140969853139522
    friction: 1.2467685558738828
  sensor_noise: 0.6634431580516766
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
    magnitude: 9.5697948213777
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
    mass: 0.3713969726797351
    friction: 0.6556669590017628
  sensor_noise: 1.2608420990445457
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
    magnitude: 9.882306768633093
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
    mass: 0.08007982800207332
    friction: 1.0365764603809904
  sensor_noise: 1.0377790381996628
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
    magnitude: 3.512389819065895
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
    mass: 0.08449835677892109
    friction: 1.0018138127595961
  sensor_noise: 1.697069431184657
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
    magnitude: 3.672401754334091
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
    mass: 0.31681078557869474
    friction: 0.6344172399339534
  sensor_noise: 0.7310401875547117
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
    magnitude: 6.429903903652253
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
    mass: 0.2945001000854485
    friction: 0.892418490731446
  sensor_noise: 1.2968192767456361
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
    magnitude: 5.521555622568711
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
    mass: 0.19934430894808797
    friction: 0.9953299629116641
  sensor_noise: 1.907124187003891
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
    magnitude: 9.231000643659673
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
    mass: 0.17768018393670704
    friction: 0.9852858947985893
  sensor_noise: 0.7066032530139448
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
    magnitude: 6.011983811478574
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
    mass: 0.16242498328946642
    friction: 1.0612627771565526
  sensor_noise: 1.777467864050494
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
    magnitude: 5.18129799038723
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
    mass: 0.25650241680374897
    friction: 0.5180244400563988
  sensor_noise: 0.5163490477822443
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
    magnitude: 9.026659401636888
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
    mass: 0.3131577117873885
    friction: 0.8644115195779944
  sensor_noise: 1.269283065274491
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
    magnitude: 9.246310784973492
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
    mass: 0.37050632618283286
    friction: 0.9588016648563545
  sensor_noise: 1.783338181265993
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
    magnitude: 5.5344120223404465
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
    mass: 0.3895473940551098
    friction: 1.0274668835069067
  sensor_noise: 0.5074800859500495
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
    magnitude: 8.585598417570267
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
    mass: 0.32979502995645826
    friction: 1.3841140834530203
  sensor_noise: 1.1259003927650264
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
    magnitude: 8.935496616130461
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
    mass: 0.07967128332736007
    friction: 0.6081922558398077
  sensor_noise: 0.9337770497836971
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
    magnitude: 8.988635492794812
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
    mass: 0.4157318264375261
    friction: 0.5135925310045607
  sensor_noise: 0.5648458163891403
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
    magnitude: 9.986342581026413
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-16
  object:
    shape: sphere
    mass: 0.3512245033287859
    friction: 1.1780791039599103
  sensor_noise: 1.367059219041498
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
    magnitude: 9.742631654278117
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-17
  object:
    shape: sphere
    mass: 0.47869080590945695
    friction: 1.0321355547465234
  sensor_noise: 0.9899727450107383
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
    magnitude: 3.366101348343082
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-18
  object:
    shape: sphere
    mass: 0.3279118931805827
    friction: 0.9883488845495629
  sensor_noise: 1.6674757232007933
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
    magnitude: 8.119234667063395
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-19
  object:
    shape: sphere
    mass: 0.17604474313434504
    friction: 0.7106626136968112
  sensor_noise: 1.4185633809696194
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
    magnitude: 8.464945086628557
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-20
  object:
    shape: sphere
    mass: 0.4457878071918183
    friction: 0.5691985752424376
  sensor_noise: 1.0597210325062167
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
    magnitude: 4.247698857454944
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-21
  object:
    shape: sphere
    mass: 0.41577438472170036
    friction: 1.260210032918903
  sensor_noise: 1.4298323409320344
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
    magnitude: 6.483319717557376
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-22
  object:
    shape: sphere
    mass: 0.45325956392319927
    friction: 1.3928123874304892
  sensor_noise: 1.303630445602744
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
    magnitude: 5.163650915623511
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
  faults: []
- name: sphere-bump-23
  object:
    shape: sphere
    mass: 0.09658234499506274
    friction: 0.7578630813216258
  sensor_noise: 1.4819591369260556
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
    magnitude: 7.272273802449594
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
    mass: 0.29200940144705295
    friction: 0.8558668083236491
  sensor_noise: 0.8163753180417677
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
    magnitude: 7.2579053988539854
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 18.09114403605353
    tremor: 0.0018757524286916372
    rate: 9.073239568295108
  label: back
  faults: []
- name: sphere-insist-1
  object:
    shape: sphere
    mass: 0.493590712810307
    friction: 1.0416872537034758
  sensor_noise: 1.518140262782895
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
    magnitude: 7.2254726918841765
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 13.501620472481502
    tremor: 0.002838794106625251
    rate: 2.638924968216431
  label: back
  faults: []
- name: sphere-insist-2
  object:
    shape: sphere
    mass: 0.16916460638916353
    friction: 1.2174396976493032
  sensor_noise: 1.789770451750848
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
    magnitude: 7.457737887770429
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.5497385421034595
    tremor: 0.07334244226568808
    rate: 7.885017132070274
  label: back
  faults: []
- name: sphere-insist-3
  object:
    shape: sphere
    mass: 0.43952875008951175
    friction: 0.7719371248755028
  sensor_noise: 1.5691356289644065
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
    magnitude: 5.441989822968101
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 4.207017326612739
    tremor: 0.05644848470980583
    rate: 6.725523129480463
  label: back
  faults: []
- name: sphere-insist-4
  object:
    shape: sphere
    mass: 0.09915740961173564
    friction: 0.8032143713971048
  sensor_noise: 1.0818740560578306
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
    magnitude: 4.2467996798297065
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.8590614328094803
    tremor: 0.0087328289908755
    rate: 6.2879949027947575
  label: back
  faults: []
- name: sphere-insist-5
  object:
    shape: sphere
    mass: 0.14693456379784597
    friction: 0.6017881628264248
  sensor_noise: 0.7730645384504036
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
    magnitude: 5.198534272462174
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.476844242101199
    tremor: 0.038527563971843745
    rate: 5.4298373561612285
  label: back
  faults: []
- name: sphere-insist-6
  object:
    shape: sphere
    mass: 0.18358233594922185
    friction: 1.1719611269103207
  sensor_noise: 0.6869924610395038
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
    magnitude: 6.12053218112713
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 16.54078675270196
    tremor: 0.07444462670032732
    rate: 2.5374725360270567
  label: back
  faults: []
- name: sphere-insist-7
  object:
    shape: sphere
    mass: 0.40584064037406564
    friction: 1.0356695369690239
  sensor_noise: 0.7497650464095365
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
    magnitude: 6.094307789459894
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 19.143826997120104
    tremor: 0.03479361512524541
    rate: 9.856240027356709
  label: back
  faults: []
- name: sphere-insist-8
  object:
    shape: sphere
    mass: 0.3425547451486464
    friction: 0.5043135992513842
  sensor_noise: 0.5544984393102892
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
    magnitude: 5.97686684109077
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 0.0010234697623268119
    tremor: 0.026243011424425644
    rate: 4.809788600316004
  label: back
  faults: []
- name: sphere-insist-9
  object:
    shape: sphere
    mass: 0.4037853851123527
    friction: 1.004717614510625
  sensor_noise: 0.7999188922068932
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
    magnitude: 4.25206339635981
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 1.2060818780490967
    tremor: 0.008270701153933224
    rate: 2.7964231168796045
  label: back
  faults: []
- name: sphere-insist-10
  object:
    shape: sphere
    mass: 0.4554922538320525
    friction: 1.494933437727616
  sensor_noise: 1.0227192513591443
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
    magnitude: 6.88844960700317
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 11.30668694733259
    tremor: 0.04607006004538937
    rate: 3.4096731115892895
  label: back
  faults: []
- name: sphere-insist-11
  object:
    shape: sphere
    mass: 0.28194058596201205
    friction: 0.6627573831470998
  sensor_noise: 0.5053704573149315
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
    magnitude: 4.6492814552979915
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 4.524070789204806
    tremor: 0.005473861481344073
    rate: 7.253823552117965
  label: back
  faults: []
- name: sphere-insist-12
  object:
    shape: sphere
    mass: 0.10051878148275728
    friction: 0.9186567757186023
  sensor_noise: 1.6410454838775133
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
    magnitude: 5.095931411925832
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 17.061418954387637
    tremor: 0.005041667951706828
    rate: 5.143576483369077
  label: back
  faults: []
- name: sphere-insist-13
  object:
    shape: sphere
    mass: 0.14672982838504944
    friction: 1.392140772594364
  sensor_noise: 1.0662279774456958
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
    magnitude: 6.547865193521062
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.405031072987526
    tremor: 0.037466991659696885
    rate: 3.229382369129109
  label: back
  faults: []
- name: sphere-insist-14
  object:
    shape: sphere
    mass: 0.1909655254115577
    friction: 0.8186622456383115
  sensor_noise: 1.757473707225889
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
    magnitude: 7.70979801614755
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 14.395779372975312
    tremor: 0.0017749597071569933
    rate: 8.357940599338017
  label: back
  faults: []
- name: sphere-insist-15
  object:
    shape: sphere
    mass: 0.1544172903197636
    friction: 1.4217553059376256
  sensor_noise: 0.7859574766794979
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
    magnitude: 6.267436899103167
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 2.7742386817471743
    tremor: 0.01101171618517629
    rate: 2.9482231544188533
  label: back
  faults: []
- name: sphere-insist-16
  object:
    shape: sphere
    mass: 0.40311702640530483
    friction: 0.5012910027546377
  sensor_noise: 1.3921076652920823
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
    magnitude: 5.504327193036772
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 17.760286172573622
    tremor: 0.01667281681031471
    rate: 6.502270256874074
  label: back
  faults: []
- name: sphere-insist-17
  object:
    shape: sphere
    mass: 0.4833120444197486
    friction: 0.6205879389706287
  sensor_noise: 0.5005050185262043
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
    magnitude: 5.429960060003747
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.012558836786226
    tremor: 0.05226267420507542
    rate: 4.347301607850076
  label: back
  faults: []
- name: sphere-insist-18
  object:
    shape: sphere
    mass: 0.30617620431217285
    friction: 0.8920987759783376
  sensor_noise: 0.8027727376480864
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
    magnitude: 7.788749614388056
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 17.673269889246992
    tremor: 0.03323703073019337
    rate: 8.126121881159268
  label: back
  faults: []
- name: sphere-insist-19
  object:
    shape: sphere
    mass: 0.23394627341950353
    friction: 1.042561052660362
  sensor_noise: 1.3461316255462201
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
    magnitude: 6.82839373705714
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 16.060603868977143
    tremor: 0.049777644571741976
    rate: 5.53555765794456
  label: back
  faults: []
- name: sphere-insist-20
  object:
    shape: sphere
    mass: 0.43445930364829005
    friction: 0.876799842643001
  sensor_noise: 1.0867468018894564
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
    magnitude: 6.600079373403117
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 1.8474918881062585
    tremor: 0.07971159407783561
    rate: 2.7213903799089767
  label: back
  faults: []
- name: sphere-insist-21
  object:
    shape: sphere
    mass: 0.2097767989506133
    friction: 0.974996329897407
  sensor_noise: 0.7318214072718201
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
    magnitude: 5.051480250820902
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 9.156149395293818
    tremor: 0.03842539701227537
    rate: 4.089405387751742
  label: back
  faults: []
- name: sphere-insist-22
  object:
    shape: sphere
    mass: 0.29904269895454744
    friction: 1.038779203491149
  sensor_noise: 1.5750147182771599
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
    magnitude: 5.5030386485655445
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 5.0039006310303735
    tremor: 0.025346561080113003
    rate: 3.1804579391112
  label: back
  faults: []
- name: sphere-insist-23
  object:
    shape: sphere
    mass: 0.06185980174295993
    friction: 1.3103164506295788
  sensor_noise: 0.9992247629822644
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
    magnitude: 7.439839899105749
    onset: 0.5
    duration: 3.0
    rise: 0.2
    off_axis_deg: 7.3822458111621785
    tremor: 0.0003642126670265
    rate: 6.96171844773459
  label: back
  faults: []
- name: sphere-approach-0
  object:
    shape: sphere
    mass: 0.15112721878646257
    friction: 0.5635425330760685
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.572924920713668
    displacement:
    - -0.021705924939924282
    - 0.025444415205034092
    - 0.20848960764489421
    turn_deg:
    - 1.1072473459776704
    - 1.1476354368136281
    - -3.3824839009013203
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.9447815207269463
    onset: 1.5241869191247437
    duration: 1.8427929182530562
    rise: 0.6648747451116803
    off_axis_deg: 13.337311985166503
    tremor: 0.07062011655810749
  label: approach
  faults: []
- name: sphere-approach-1
  object:
    shape: sphere
    mass: 0.46952407133425605
    friction: 0.8877107632791084
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1086369578017814
    displacement:
    - -0.20865244240168157
    - -0.25834521990626685
    - 0.3093656367076604
    turn_deg:
    - -1.002198675943614
    - 5.1619128922179645
    - 23.2271029860442
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.8098238942303253
    duration: 1.5342150676855368
    rise: 0.4209854681446658
    off_axis_deg: 15.663221881310832
    tremor: 0.022626792148322743
  label: approach
  faults: []
- name: sphere-approach-2
  object:
    shape: sphere
    mass: 0.2673434711933142
    friction: 0.6841552557880918
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9274225062620762
    displacement:
    - -0.3554083689847976
    - 0.19584778637633643
    - 0.2680866962960453
    turn_deg:
    - 1.4649674700172377
    - 1.229307132476883
    - 45.34795380021092
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.475270744057929
    onset: 2.2513203104266823
    duration: 1.6226223678455418
    rise: 0.5515647924615029
    off_axis_deg: 5.118642378136078
    tremor: 0.040324583646536176
  label: approach
  faults: []
- name: sphere-approach-3
  object:
    shape: sphere
    mass: 0.07283794556020418
    friction: 1.091448613243449
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9576351888859191
    displacement:
    - 0.11951046169703995
    - -0.27099957085071485
    - 0.04381588104166817
    turn_deg:
    - 0.9384674574256519
    - -1.2954465479419468
    - -66.17315813118077
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.119801193384257
    onset: 1.7896908191176695
    duration: 1.9283893127649263
    rise: 0.6322943330599711
    off_axis_deg: 7.117008357521293
    tremor: 0.07205780729143127
  label: approach
  faults: []
- name: sphere-approach-4
  object:
    shape: sphere
    mass: 0.23303404521187998
    friction: 0.7828136073253443
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9304207152960265
    displacement:
    - -0.16512497235362184
    - 0.016113900557785305
    - -0.30040090140373793
    turn_deg:
    - -1.1376356344555305
    - -13.346810201022798
    - 40.52297265763107
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.7645821046105383
    onset: 1.5157828554534665
    duration: 1.4531455119104482
    rise: 0.3917417551350748
    off_axis_deg: 2.9499015448374055
    tremor: 0.035947624270088914
  label: approach
  faults: []
- name: sphere-approach-5
  object:
    shape: sphere
    mass: 0.19564763933521723
    friction: 1.034907703979957
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0880862974642096
    displacement:
    - 0.2594889824112445
    - 0.06888493303865097
    - -0.4176097019304137
    turn_deg:
    - 1.7375407359099562
    - 7.7065679889118215
    - 34.66052719752638
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.157312337869427
    onset: 2.3001113193855955
    duration: 1.4370447694792379
    rise: 0.26927423036329445
    off_axis_deg: 6.126326900938929
    tremor: 0.0017331672428135914
  label: approach
  faults: []
- name: sphere-approach-6
  object:
    shape: sphere
    mass: 0.0592706395623627
    friction: 0.7894485401118578
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.1921926793776132
    displacement:
    - 0.5137722671385719
    - -0.12885836176234358
    - 0.031083329002080703
    turn_deg:
    - 5.371642093467911
    - 2.928901731791961
    - 43.886709822109566
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.134997378380805
    onset: 1.8671184003594323
    duration: 1.3411366682555368
    rise: 0.5355727166193958
    off_axis_deg: 14.456800838850594
    tremor: 0.012239503863521559
  label: approach
  faults: []
- name: sphere-approach-7
  object:
    shape: sphere
    mass: 0.2550893749910577
    friction: 1.4779859114710316
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9155893535746619
    displacement:
    - 0.1785354818773119
    - 0.14081858450673873
    - 0.18509177605283572
    turn_deg:
    - 4.5687820580790355
    - -1.6811230357650595
    - -69.15971215978848
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.280051266794614
    onset: 2.2244045792979192
    duration: 1.2785085471716175
    rise: 0.405010140825012
    off_axis_deg: 7.952646020234777
    tremor: 0.00917288496559558
  label: approach
  faults: []
- name: sphere-approach-8
  object:
    shape: sphere
    mass: 0.1248771175949676
    friction: 0.9964081387192537
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.2023483242123805
    displacement:
    - 0.0034795935073865026
    - -0.5939417706513777
    - 0.04754734474411738
    turn_deg:
    - -3.250594347812439
    - 15.799107699893964
    - 19.05231267913986
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.937928726661991
    onset: 1.9382087811807618
    duration: 1.5001159373649844
    rise: 0.6075448088608738
    off_axis_deg: 11.303327233835432
    tremor: 0.039709114537486975
  label: approach
  faults: []
- name: sphere-approach-9
  object:
    shape: sphere
    mass: 0.19784196952564448
    friction: 1.248679463483804
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7358882835090499
    displacement:
    - -0.1026866349147412
    - 0.2557836394589206
    - -0.12005784564009013
    turn_deg:
    - -2.846040283931203
    - 28.857029594833737
    - 27.675047388926558
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.1335906456399996
    onset: 1.5128852058173323
    duration: 1.5878293126139544
    rise: 0.3658996601314345
    off_axis_deg: 7.209885131798181
    tremor: 0.009476622040605022
  label: approach
  faults: []
- name: sphere-approach-10
  object:
    shape: sphere
    mass: 0.4953712107394457
    friction: 1.0408973688595737
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0517070297801179
    displacement:
    - 0.21587169383951144
    - 0.30663747024046845
    - 0.02421489737304316
    turn_deg:
    - 0.21885494661538127
    - -15.181230224211241
    - 32.12389509968466
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.547530794535906
    onset: 2.4171173307747083
    duration: 1.4030392325897805
    rise: 0.355308619360023
    off_axis_deg: 14.764302850666109
    tremor: 0.03427126999431093
  label: approach
  faults: []
- name: sphere-approach-11
  object:
    shape: sphere
    mass: 0.4846943969829468
    friction: 0.6128749360817851
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8281231824892868
    displacement:
    - -0.21486000569672176
    - -0.20331188351862156
    - 0.16075987525271473
    turn_deg:
    - -4.682370513269316
    - 1.712195308713951
    - -57.20646774576541
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.2140566949346323
    duration: 1.499581645009464
    rise: 0.34770101259317876
    off_axis_deg: 5.053702861672386
    tremor: 0.05671332795173968
  label: approach
  faults: []
- name: sphere-approach-12
  object:
    shape: sphere
    mass: 0.34538542373423686
    friction: 1.3983872073256918
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7323149558126206
    displacement:
    - -0.3109458929090481
    - 0.05103307618173163
    - -0.15322819913627814
    turn_deg:
    - 15.829665154629568
    - -21.15252999388092
    - -25.899809470156043
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.0715028853274027
    onset: 1.771383299998436
    duration: 1.4055854037893005
    rise: 0.5132755477006217
    off_axis_deg: 3.037970414103859
    tremor: 0.024076187992437603
  label: approach
  faults: []
- name: sphere-approach-13
  object:
    shape: sphere
    mass: 0.29306050169385267
    friction: 1.2522611784432938
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.717713696359051
    displacement:
    - 0.17090853962289307
    - -0.027761497998369904
    - 0.20684038060638116
    turn_deg:
    - -1.5517585620793626
    - 0.7607847903448958
    - 31.508679712762216
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.371923572229835
    onset: 1.6403899602374514
    duration: 2.255610384988192
    rise: 0.7889203383281354
    off_axis_deg: 19.8667294650923
    tremor: 0.03682911254832183
  label: approach
  faults: []
- name: sphere-approach-14
  object:
    shape: sphere
    mass: 0.1975970082639718
    friction: 1.4651109550681567
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.6987267794913679
    displacement:
    - -0.04687524860088374
    - -0.2763909142046735
    - 0.1252489537325977
    turn_deg:
    - 9.12897177778892
    - 14.016196745777872
    - -14.272025270366967
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.4261815538471243
    onset: 2.112064507738081
    duration: 1.7718117782052232
    rise: 0.3858222471624427
    off_axis_deg: 19.574322076515685
    tremor: 0.07035491093913838
  label: approach
  faults: []
- name: sphere-approach-15
  object:
    shape: sphere
    mass: 0.4090951029377517
    friction: 0.758453762930098
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7095279528596579
    displacement:
    - -0.019603109331632257
    - -0.10923083264104742
    - -0.20909993806667102
    turn_deg:
    - -12.649733504688978
    - 24.294667616066498
    - -86.53680913336848
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.7158845574823975
    onset: 1.2974113634502737
    duration: 2.0422003846183374
    rise: 0.5643122628571668
    off_axis_deg: 14.751330611409214
    tremor: 0.02882278838208756
  label: approach
  faults: []
- name: sphere-approach-16
  object:
    shape: sphere
    mass: 0.44891363938224954
    friction: 1.066194227284358
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.24392093193557
    displacement:
    - -0.11463415332185087
    - 0.29026166676457754
    - 0.4920763186103061
    turn_deg:
    - -22.17766781797643
    - -12.951240191961405
    - 35.05301973344092
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.6726093801579305
    duration: 1.824733359127536
    rise: 0.5818703078454186
    off_axis_deg: 6.790837359986382
    tremor: 0.028682165010778266
  label: approach
  faults: []
- name: sphere-approach-17
  object:
    shape: sphere
    mass: 0.2908580030289758
    friction: 0.9093686716547467
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.9167361549357015
    displacement:
    - 0.4718187716343308
    - 0.01883719915669225
    - -0.021736971856841075
    turn_deg:
    - 1.6343515477880908
    - 1.5389546503500842
    - 6.451094550237642
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 1.5621225692676384
    duration: 1.9546442035695928
    rise: 0.6185892641779862
    off_axis_deg: 3.5700149863035535
    tremor: 0.0681768342177939
  label: approach
  faults: []
- name: sphere-approach-18
  object:
    shape: sphere
    mass: 0.21678124209581512
    friction: 0.6579324041786777
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.089059440236715
    displacement:
    - 0.22287784100598046
    - -0.249492434804535
    - 0.2524918446180665
    turn_deg:
    - -28.863386540486353
    - -6.768033067882977
    - 11.78869437175834
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 2.161338567844217
    duration: 1.778413656839251
    rise: 0.3635432494184436
    off_axis_deg: 17.95370113083735
    tremor: 0.011188162816253238
  label: approach
  faults: []
- name: sphere-approach-19
  object:
    shape: sphere
    mass: 0.20297083847368863
    friction: 0.8829176332141522
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.0584608131421958
    displacement:
    - 0.21712679253792477
    - 0.23970548920309667
    - 0.23502991607770127
    turn_deg:
    - -2.1583613845217435
    - -10.771633405392306
    - 88.59069377981683
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.852919460165068
    onset: 2.463202057835826
    duration: 1.6452756763452863
    rise: 0.29964404616804613
    off_axis_deg: 4.092620955922579
    tremor: 0.060810184139779774
  label: approach
  faults: []
- name: sphere-approach-20
  object:
    shape: sphere
    mass: 0.1741749137768344
    friction: 1.2783589041328285
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 1.107675009005946
    displacement:
    - 0.4562796531502504
    - -0.16143181577033613
    - -0.3516386411905988
    turn_deg:
    - -2.337579470536398
    - 9.021510645136562
    - 3.285414904386073
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.512806263226883
    onset: 1.6612331847833859
    duration: 1.4802199778954996
    rise: 0.21096926158130594
    off_axis_deg: 0.8086099563931337
    tremor: 0.04799990639216612
  label: approach
  faults: []
- name: sphere-approach-21
  object:
    shape: sphere
    mass: 0.1460111509320415
    friction: 1.4596673852132012
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.8121812754513883
    displacement:
    - 0.2258652403566877
    - 0.18132592947695997
    - -0.015036430524714312
    turn_deg:
    - -17.243405016247497
    - 8.912587148562421
    - -68.327187002827
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.449959842900023
    onset: 1.7295673486303293
    duration: 2.220402546407862
    rise: 0.7507926966625424
    off_axis_deg: 5.3911473543189175
    tremor: 0.022819124745216728
  label: approach
  faults: []
- name: sphere-approach-22
  object:
    shape: sphere
    mass: 0.2376246473137244
    friction: 0.8592570289150188
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7733326841078312
    displacement:
    - -0.15279782564460603
    - -0.06623784246700358
    - -0.2452459399760816
    turn_deg:
    - 3.798488486420568
    - -8.853853897045287
    - 37.261594779268634
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.419964593414575
    onset: 1.8999197475829093
    duration: 1.1605462676784657
    rise: 0.22799621224491254
    off_axis_deg: 4.561406126425922
    tremor: 0.02356614981875162
  label: approach
  faults: []
- name: sphere-approach-23
  object:
    shape: sphere
    mass: 0.07400315821001327
    friction: 1.3692393550784763
  sensor_noise: 1.0
  hand_errors:
    encoder_noise_deg: 0.1
    encoder_bias_deg: 2.0
    encoder_backlash_deg: 1.0
    biotac_gain_spread: 0.2
    biotac_offset_counts: 70.0
    frame_jitter_s: 0.001
  approach:
    duration: 0.7645068769409803
    displacement:
    - -0.09536532357594893
    - -0.2274836513227649
    - -0.004819617364017589
    turn_deg:
    - -0.6653812041494102
    - -13.088385069701431
    - -30.55898470026346
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.5120002721273567
    onset: 1.7402917572333148
    duration: 2.1333217831105085
    rise: 0.7634054858470241
    off_axis_deg: 1.3617093819378745
    tremor: 0.04343729856416936
  label: approach
  faults: []
- name: sphere-sequence-front-up
  object:
    shape: sphere
    mass: 0.2109581639927291
    friction: 1.377645112763495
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
    magnitude: 1.2141426360854464
    onset: 0.5
    duration: 1.6944112654199022
    rise: 0.4277195787650657
    off_axis_deg: 8.8736317777898
    tremor: 0.07225521502848305
  - kind: pull
    direction: up
    magnitude: 2.0654950281328524
    onset: 2.9944112654199024
    duration: 1.945676374796741
    rise: 0.45923215456617916
    off_axis_deg: 18.802751664480496
    tremor: 0.06048282642438085
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.740087640216643
    duration: 1.8128625898675412
    rise: 0.7645135721727816
    off_axis_deg: 10.623167445665423
    tremor: 0.02566140155625134
  label: sequence
  faults: []
- name: sphere-sequence-front-down
  object:
    shape: sphere
    mass: 0.48673279970612177
    friction: 0.8951608421601601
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
    magnitude: 3.510449775416303
    onset: 0.5
    duration: 1.9945792276367666
    rise: 0.5941465139202554
    off_axis_deg: 0.9273973208432307
    tremor: 0.022290124915077467
  - kind: pull
    direction: down
    magnitude: 3.746605781119651
    onset: 3.294579227636767
    duration: 2.007979132024361
    rise: 0.6364861818881209
    off_axis_deg: 6.137222468599459
    tremor: 0.07670051861265374
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 6.102558359661128
    duration: 1.7944228805627012
    rise: 0.7137082060158704
    off_axis_deg: 11.69881290624226
    tremor: 0.07670133811349829
  label: sequence
  faults: []
- name: sphere-sequence-front-twist
  object:
    shape: sphere
    mass: 0.4348372786997865
    friction: 0.7619394074429482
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
    magnitude: 2.025994960618239
    onset: 0.5
    duration: 1.593632934388138
    rise: 0.36974381648631816
    off_axis_deg: 6.7810431285495865
    tremor: 0.015514111080932818
  - kind: torque
    axis: -pitch
    magnitude: 0.012534062752384906
    onset: 2.8936329343881377
    duration: 1.4096667166041474
    rise: 0.34534385458855144
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.060000133148544
    onset: 5.103299650992285
    duration: 2.0287707801015973
    rise: 0.5981358971760498
    off_axis_deg: 18.252084625885566
    tremor: 0.020927244178737096
  label: sequence
  faults: []
- name: sphere-sequence-front-bump
  object:
    shape: sphere
    mass: 0.25601680867555304
    friction: 1.4380236673824527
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
    magnitude: 2.538896554023596
    onset: 0.5
    duration: 2.0092927683762953
    rise: 0.7629546613603431
    off_axis_deg: 0.9967709189142204
    tremor: 0.0620033804920541
  - kind: impulse
    direction: back
    magnitude: 8.863958256737105
    onset: 3.309292768376295
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.908983090551485
    onset: 4.129292768376295
    duration: 1.6978067993877883
    rise: 0.629506216448459
    off_axis_deg: 6.883236387623994
    tremor: 0.04688903864163052
  label: sequence
  faults: []
- name: sphere-sequence-up-front
  object:
    shape: sphere
    mass: 0.26094158632565734
    friction: 0.6073517800549048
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
    magnitude: 1.3040691508071953
    onset: 0.5
    duration: 1.894839478530129
    rise: 0.571801690837438
    off_axis_deg: 12.551026372478384
    tremor: 0.01961952464352531
  - kind: pull
    direction: front
    magnitude: 1.8640888242338094
    onset: 3.1948394785301293
    duration: 2.176496827363955
    rise: 0.725680299124106
    off_axis_deg: 1.5223326962036232
    tremor: 0.02434680408327864
  - kind: pull
    direction: back
    magnitude: 4.851875732938102
    onset: 6.171336305894084
    duration: 1.7700824796781285
    rise: 0.7523010790377958
    off_axis_deg: 8.848578603705992
    tremor: 0.03179574020274704
  label: sequence
  faults: []
- name: sphere-sequence-up-down
  object:
    shape: sphere
    mass: 0.36753997479396894
    friction: 0.8660044691437846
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
    magnitude: 1.1202174201247583
    onset: 0.5
    duration: 1.8301293573334105
    rise: 0.675989060944522
    off_axis_deg: 18.43627132790902
    tremor: 0.04811809118309851
  - kind: pull
    direction: down
    magnitude: 2.210806385937355
    onset: 3.13012935733341
    duration: 1.4276318814245263
    rise: 0.3258092211450887
    off_axis_deg: 15.729535837467033
    tremor: 0.06417802529328405
  - kind: pull
    direction: back
    magnitude: 4.752214998126497
    onset: 5.357761238757936
    duration: 1.2061155585044578
    rise: 0.35483569356676126
    off_axis_deg: 16.45766269434036
    tremor: 0.0710005147705774
  label: sequence
  faults: []
- name: sphere-sequence-up-twist
  object:
    shape: sphere
    mass: 0.2769655249913744
    friction: 0.8601171161167632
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
    magnitude: 4.737081270221601
    onset: 0.5
    duration: 1.2727598618296962
    rise: 0.2565758001631294
    off_axis_deg: 11.02749130763405
    tremor: 0.036418778793798144
  - kind: torque
    axis: pitch
    magnitude: 0.013497003450545643
    onset: 2.572759861829696
    duration: 0.8373949621845601
    rise: 0.21901400032497495
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.62625389828054
    onset: 4.210154824014256
    duration: 1.99747056810229
    rise: 0.7224390222473069
    off_axis_deg: 9.369116663810377
    tremor: 0.05370037162783748
  label: sequence
  faults: []
- name: sphere-sequence-up-bump
  object:
    shape: sphere
    mass: 0.43723336330293894
    friction: 1.3711094813660631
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
    magnitude: 4.405744794066942
    onset: 0.5
    duration: 2.129735486700067
    rise: 0.7342496798095397
    off_axis_deg: 9.387317825368608
    tremor: 0.0792047049346759
  - kind: impulse
    direction: up
    magnitude: 7.8930075000519935
    onset: 3.429735486700067
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.1094065412256655
    onset: 4.249735486700067
    duration: 1.9349148070675182
    rise: 0.7761042897072985
    off_axis_deg: 18.348097930422604
    tremor: 0.059704940254913075
  label: sequence
  faults: []
- name: sphere-sequence-down-front
  object:
    shape: sphere
    mass: 0.4779535397900112
    friction: 0.9395213610831542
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
    magnitude: 3.560713241163804
    onset: 0.5
    duration: 1.7254748854350268
    rise: 0.7425138698594456
    off_axis_deg: 1.247920274401837
    tremor: 0.05988243978803271
  - kind: pull
    direction: front
    magnitude: 1.6860525539215208
    onset: 3.0254748854350266
    duration: 1.9612550772009762
    rise: 0.7328161547613801
    off_axis_deg: 11.675183017018488
    tremor: 0.07675011266811214
  - kind: pull
    direction: back
    magnitude: 3.636469913148842
    onset: 5.786729962636003
    duration: 1.826288193087343
    rise: 0.7513042901560121
    off_axis_deg: 1.892615492942007
    tremor: 0.0007615941265347903
  label: sequence
  faults: []
- name: sphere-sequence-down-up
  object:
    shape: sphere
    mass: 0.13428605930970883
    friction: 1.3819733766377835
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
    magnitude: 2.825771809133165
    onset: 0.5
    duration: 1.2059445750756592
    rise: 0.3754543587769076
    off_axis_deg: 4.387726253086736
    tremor: 0.014121421849794941
  - kind: pull
    direction: up
    magnitude: 2.5041136732470597
    onset: 2.5059445750756595
    duration: 1.5611641630631454
    rise: 0.2387041466999778
    off_axis_deg: 1.2372090415066994
    tremor: 0.05186903286605125
  - kind: pull
    direction: back
    magnitude: 2.9164214497454872
    onset: 4.867108738138804
    duration: 1.0914584987202984
    rise: 0.24972249213331152
    off_axis_deg: 5.4237137180425865
    tremor: 0.012326324519187191
  label: sequence
  faults: []
- name: sphere-sequence-down-twist
  object:
    shape: sphere
    mass: 0.3845601628878585
    friction: 0.817400354906557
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
    magnitude: 1.8753953283299105
    onset: 0.5
    duration: 1.5481800688269136
    rise: 0.6108179965772775
    off_axis_deg: 5.823972031592117
    tremor: 0.06318483638793543
  - kind: torque
    axis: -pitch
    magnitude: 0.03610428547165862
    onset: 2.848180068826913
    duration: 1.0366169891639494
    rise: 0.4004316130736151
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.684797057990862
    duration: 1.5075603126802717
    rise: 0.5353855033218624
    off_axis_deg: 9.066305453058106
    tremor: 0.02956435485525323
  label: sequence
  faults: []
- name: sphere-sequence-down-bump
  object:
    shape: sphere
    mass: 0.06289939988439817
    friction: 1.1730390354795284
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
    magnitude: 3.1819853878978535
    onset: 0.5
    duration: 1.687617584394887
    rise: 0.5262955947006166
    off_axis_deg: 7.527219329729786
    tremor: 0.041427149095496135
  - kind: impulse
    direction: left
    magnitude: 3.00737868294633
    onset: 2.9876175843948873
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.4056836756266304
    onset: 3.8076175843948876
    duration: 1.4374375512713677
    rise: 0.3363774755524707
    off_axis_deg: 19.710951554401248
    tremor: 0.05244751676825945
  label: sequence
  faults: []
- name: sphere-sequence-twist-front
  object:
    shape: sphere
    mass: 0.1728648241231835
    friction: 0.9254500373126912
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
    magnitude: 0.03814073598227846
    onset: 0.5
    duration: 1.4971117546698538
    rise: 0.3857106057336064
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 4.250928529507089
    onset: 2.797111754669854
    duration: 1.6037775169072452
    rise: 0.6161889217675043
    off_axis_deg: 6.368252452102352
    tremor: 0.06262308447236002
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.200889271577099
    duration: 2.1615778310169738
    rise: 0.7734011321126677
    off_axis_deg: 8.149479353649982
    tremor: 0.030172633426371442
  label: sequence
  faults: []
- name: sphere-sequence-twist-up
  object:
    shape: sphere
    mass: 0.11042859864360988
    friction: 1.3170307192131894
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
    axis: roll
    magnitude: 0.037441081445328504
    onset: 0.5
    duration: 1.0093889219787524
    rise: 0.2710549746274756
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 2.8249009608998303
    onset: 2.3093889219787522
    duration: 1.4158753399347357
    rise: 0.3349349327355296
    off_axis_deg: 18.56583363401413
    tremor: 0.022725580247712703
  - kind: pull
    direction: back
    magnitude: 4.980982757257399
    onset: 4.525264261913488
    duration: 2.1270680325878475
    rise: 0.645529724539762
    off_axis_deg: 19.65120770563617
    tremor: 0.07178451141675309
  label: sequence
  faults: []
- name: sphere-sequence-twist-down
  object:
    shape: sphere
    mass: 0.14468894071790178
    friction: 1.284932311186553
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
    magnitude: 0.03367536666713657
    onset: 0.5
    duration: 1.3132622575347903
    rise: 0.28654379042010203
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 3.522284029816629
    onset: 2.6132622575347906
    duration: 2.2472722861454093
    rise: 0.7585897299763789
    off_axis_deg: 1.9721083238562631
    tremor: 0.06426091161723217
  - kind: pull
    direction: back
    magnitude: 4.6921335080619775
    onset: 5.6605345436802
    duration: 1.276255396460598
    rise: 0.44650265568409275
    off_axis_deg: 10.148946603925943
    tremor: 0.07016732997226688
  label: sequence
  faults: []
- name: sphere-sequence-twist-bump
  object:
    shape: sphere
    mass: 0.12879763754733242
    friction: 1.2771062299656655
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
    magnitude: 0.029696989267996646
    onset: 0.5
    duration: 1.5524668976968585
    rise: 0.5681218633654803
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: impulse
    direction: down
    magnitude: 3.289426799517629
    onset: 2.852466897696859
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.060547490474873
    onset: 3.672466897696859
    duration: 1.750969589438039
    rise: 0.7329096007137978
    off_axis_deg: 4.279872760686228
    tremor: 0.017466336492719545
  label: sequence
  faults: []
- name: sphere-sequence-bump-front
  object:
    shape: sphere
    mass: 0.15586175171591335
    friction: 1.340391402483612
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
    magnitude: 8.563753921405443
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 2.6436591815796935
    onset: 1.32
    duration: 1.891392508102298
    rise: 0.7880719075983804
    off_axis_deg: 0.5912931809306632
    tremor: 0.008741171544524359
  - kind: pull
    direction: back
    magnitude: 4.310585001427272
    onset: 4.011392508102298
    duration: 1.628379653646386
    rise: 0.2574786194416256
    off_axis_deg: 19.407507252468587
    tremor: 0.07888590262785687
  label: sequence
  faults: []
- name: sphere-sequence-bump-up
  object:
    shape: sphere
    mass: 0.05932611497436738
    friction: 0.8862650657188874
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
    magnitude: 8.843761455115361
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 3.190746544716113
    onset: 1.32
    duration: 1.5321788584853817
    rise: 0.45561576513195784
    off_axis_deg: 0.711646368913379
    tremor: 0.026881919266735235
  - kind: pull
    direction: back
    magnitude: 3.0802655450071117
    onset: 3.6521788584853816
    duration: 1.5430110302322817
    rise: 0.23999834496539113
    off_axis_deg: 19.263207275957896
    tremor: 0.005837870135186361
  label: sequence
  faults: []
- name: sphere-sequence-bump-down
  object:
    shape: sphere
    mass: 0.45938110931973025
    friction: 0.5379218250906864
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
    magnitude: 6.355462049981591
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 2.67324083329285
    onset: 1.32
    duration: 1.702181280780005
    rise: 0.3140007573298861
    off_axis_deg: 17.96069474116809
    tremor: 0.03836823415184039
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.822181280780005
    duration: 1.498608080643447
    rise: 0.6342890842977561
    off_axis_deg: 10.808377605589945
    tremor: 0.051656121348797594
  label: sequence
  faults: []
- name: sphere-sequence-bump-twist
  object:
    shape: sphere
    mass: 0.4897977711370017
    friction: 1.4109290751210275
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
    direction: left
    magnitude: 3.8126584015340175
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: torque
    axis: -pitch
    magnitude: 0.015517945051924466
    onset: 1.32
    duration: 1.6202333169274676
    rise: 0.48409876744696895
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.9880889550030933
    onset: 3.7402333169274673
    duration: 1.754966373897755
    rise: 0.2656132720944546
    off_axis_deg: 3.3162604030395815
    tremor: 0.06765395911109504
  label: sequence
  faults: []
