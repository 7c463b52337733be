seed: 1
trials:
- name: cube-back-0
  object:
    shape: cube
    mass: 0.0707092974820154
  grasp_force: 2.270278217795561
  sensor_noise: 0.7162394190794505
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.247325808041942
    onset: 0.5
    duration: 1.8655181825631495
    rise: 0.7691896682823465
    off_axis_deg: 16.554051876408835
    tremor: 0.032735930909532904
  label: back
- name: cube-back-1
  object:
    shape: cube
    mass: 0.07297562126038357
  grasp_force: 1.7165354679458409
  sensor_noise: 1.6302696630122098
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.3189268659963687
    onset: 0.5
    duration: 1.87478608033145
    rise: 0.522885987931567
    off_axis_deg: 6.0638965858329
    tremor: 0.03627983115845212
  label: back
- name: cube-back-2
  object:
    shape: cube
    mass: 0.04804250183482989
  grasp_force: 1.9418677918682774
  sensor_noise: 0.8051828610142244
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.00145869052021
    onset: 0.5
    duration: 1.3536741348553378
    rise: 0.35738800426510975
    off_axis_deg: 9.703819488632702
    tremor: 0.0784589759840991
  label: back
- name: cube-back-3
  object:
    shape: cube
    mass: 0.09769943161982722
  grasp_force: 2.13487396446412
  sensor_noise: 1.3118402833211513
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.6426080351005075
    onset: 0.5
    duration: 1.8450825116785152
    rise: 0.36613472242722256
    off_axis_deg: 10.321371710957575
    tremor: 0.009269248997661626
  label: back
- name: cube-back-4
  object:
    shape: cube
    mass: 0.07740938533225003
  grasp_force: 2.1660098686053786
  sensor_noise: 1.4195049515795608
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.1583715066568114
    onset: 0.5
    duration: 1.920391107156557
    rise: 0.7503786228745417
    off_axis_deg: 9.186717657708074
    tremor: 0.004987966331990048
  label: back
- name: cube-back-5
  object:
    shape: cube
    mass: 0.07847969014836251
  grasp_force: 2.211579703088394
  sensor_noise: 1.389411527156426
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.359526084125635
    onset: 0.5
    duration: 1.5127055857073906
    rise: 0.3560584686423339
    off_axis_deg: 10.21777768933066
    tremor: 0.06024241661617423
  label: back
- name: cube-back-6
  object:
    shape: cube
    mass: 0.048875322147097396
  grasp_force: 2.191776031471566
  sensor_noise: 1.5249303590048857
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.766465036080541
    onset: 0.5
    duration: 2.0339130777270515
    rise: 0.6722581649328807
    off_axis_deg: 3.8264785211440056
    tremor: 0.006524209389081017
  label: back
- name: cube-back-7
  object:
    shape: cube
    mass: 0.09131361845722422
  grasp_force: 2.216770097706601
  sensor_noise: 1.8148056446248708
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.096193554454873
    onset: 0.5
    duration: 1.2881101116374907
    rise: 0.4831458316152742
    off_axis_deg: 12.914417911498957
    tremor: 0.05759275068069544
  label: back
- name: cube-back-8
  object:
    shape: cube
    mass: 0.09013415299001645
  grasp_force: 1.8691266964187252
  sensor_noise: 0.8228272507444604
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.220219332580038
    onset: 0.5
    duration: 2.0581684390314323
    rise: 0.5835988280399528
    off_axis_deg: 3.0104966084235496
    tremor: 0.038576991055946926
  label: back
- name: cube-back-9
  object:
    shape: cube
    mass: 0.09368295173177041
  grasp_force: 1.9536301441672623
  sensor_noise: 1.3842530931260721
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.6938395486117557
    onset: 0.5
    duration: 1.6580564402396938
    rise: 0.21469440649601793
    off_axis_deg: 16.536506591134422
    tremor: 0.07084162133679574
  label: back
- name: cube-back-10
  object:
    shape: cube
    mass: 0.07962132283123141
  grasp_force: 1.8473313603459065
  sensor_noise: 1.6527754983443814
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.325099338657845
    onset: 0.5
    duration: 1.1709073913640442
    rise: 0.3270048455645064
    off_axis_deg: 16.509756267871115
    tremor: 0.013160581317928105
  label: back
- name: cube-back-11
  object:
    shape: cube
    mass: 0.06250881978979851
  grasp_force: 1.8900428999341785
  sensor_noise: 1.5370055529166118
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.585024648867946
    onset: 0.5
    duration: 1.11122034348021
    rise: 0.3071431269046232
    off_axis_deg: 5.2498942550020296
    tremor: 0.033695105138316424
  label: back
- name: cube-back-12
  object:
    shape: cube
    mass: 0.04635527420243947
  grasp_force: 2.0798959676219346
  sensor_noise: 1.0706364048297985
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.6154640442735775
    onset: 0.5
    duration: 1.7370350869899278
    rise: 0.6351763628457434
    off_axis_deg: 17.346410112843984
    tremor: 0.050570809400013364
  label: back
- name: cube-back-13
  object:
    shape: cube
    mass: 0.08861646112637794
  grasp_force: 1.9050768343640678
  sensor_noise: 1.3155039345026833
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.984564760474512
    onset: 0.5
    duration: 1.2880289560832812
    rise: 0.31777813106885205
    off_axis_deg: 5.137349344542055
    tremor: 0.0058552057912772786
  label: back
- name: cube-back-14
  object:
    shape: cube
    mass: 0.0554681871398042
  grasp_force: 2.157877119526432
  sensor_noise: 1.546840356024622
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.504954005712377
    onset: 0.5
    duration: 1.3718489036225259
    rise: 0.2772039273903017
    off_axis_deg: 13.299684927239214
    tremor: 0.03647431704349991
  label: back
- name: cube-back-15
  object:
    shape: cube
    mass: 0.07519109960953188
  grasp_force: 2.2038107621653653
  sensor_noise: 1.5897104154685557
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.793585237377937
    onset: 0.5
    duration: 1.4763940568881402
    rise: 0.4190043581051354
    off_axis_deg: 2.1946932801339347
    tremor: 0.016259323526991727
  label: back
- name: cube-back-16
  object:
    shape: cube
    mass: 0.05702838933664787
  grasp_force: 1.8884803373613812
  sensor_noise: 0.9695717882299065
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.886759902479019
    onset: 0.5
    duration: 1.8882847241983838
    rise: 0.5460198297517713
    off_axis_deg: 15.822678963456106
    tremor: 0.060741480043166395
  label: back
- name: cube-back-17
  object:
    shape: cube
    mass: 0.0758192638314254
  grasp_force: 2.2506153543025476
  sensor_noise: 1.5344452331706213
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.308335234002155
    onset: 0.5
    duration: 1.6421283174019892
    rise: 0.5002138584421226
    off_axis_deg: 4.256619906806687
    tremor: 0.010615703803742979
  label: back
- name: cube-back-18
  object:
    shape: cube
    mass: 0.07036389535176238
  grasp_force: 2.1710511755581754
  sensor_noise: 0.9425096642082792
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.1025180926490163
    onset: 0.5
    duration: 1.5655966723049988
    rise: 0.6612630559455
    off_axis_deg: 19.299354879594716
    tremor: 0.0321308979110814
  label: back
- name: cube-back-19
  object:
    shape: cube
    mass: 0.05771405533976175
  grasp_force: 2.2081990223802377
  sensor_noise: 0.6866904987732197
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.7512989702618733
    onset: 0.5
    duration: 1.7148985198530298
    rise: 0.6401542766442221
    off_axis_deg: 4.637997569242769
    tremor: 0.06729823941539095
  label: back
- name: cube-back-20
  object:
    shape: cube
    mass: 0.0634044731163917
  grasp_force: 2.2848156877293735
  sensor_noise: 1.4378922266226601
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.08610048852967
    onset: 0.5
    duration: 1.632451440174663
    rise: 0.6161737008217492
    off_axis_deg: 7.911128421048574
    tremor: 0.07527473501295213
  label: back
- name: cube-back-21
  object:
    shape: cube
    mass: 0.05207219204347987
  grasp_force: 2.2929313407321272
  sensor_noise: 1.6374587930057276
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.5660543580224133
    onset: 0.5
    duration: 1.4825592334007276
    rise: 0.4158721558955662
    off_axis_deg: 7.629858652798401
    tremor: 0.04030423601556237
  label: back
- name: cube-back-22
  object:
    shape: cube
    mass: 0.04100336929812263
  grasp_force: 1.9961429359660376
  sensor_noise: 1.957397620170332
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.9928718363064486
    onset: 0.5
    duration: 1.4812313603206937
    rise: 0.3712791372713471
    off_axis_deg: 4.18562085235571
    tremor: 0.07240020566545036
  label: back
- name: cube-back-23
  object:
    shape: cube
    mass: 0.04100963708081278
  grasp_force: 1.8821053559597063
  sensor_noise: 1.9985388234859063
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.396178087437088
    onset: 0.5
    duration: 1.5812662817729868
    rise: 0.35728807771399373
    off_axis_deg: 16.120714150542472
    tremor: 0.05042542043547826
  label: back
- name: cube-back-24
  object:
    shape: cube
    mass: 0.061761811423470904
  grasp_force: 2.1564732707500895
  sensor_noise: 0.5397268233559585
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.487418279480424
    onset: 0.5
    duration: 1.602039574986816
    rise: 0.4680877710406712
    off_axis_deg: 2.5524137299213923
    tremor: 0.017800549275701797
  label: back
- name: cube-back-25
  object:
    shape: cube
    mass: 0.07372309540598257
  grasp_force: 1.9326614693935722
  sensor_noise: 1.687484308385511
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.445066739147976
    onset: 0.5
    duration: 1.875734539694432
    rise: 0.5630819535665088
    off_axis_deg: 12.0364689551713
    tremor: 0.023009248175679654
  label: back
- name: cube-back-26
  object:
    shape: cube
    mass: 0.08696562807557012
  grasp_force: 1.8507605469026491
  sensor_noise: 0.6128166677216067
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.1600448203858766
    onset: 0.5
    duration: 2.1194447553508047
    rise: 0.7777187470659368
    off_axis_deg: 10.584456152607203
    tremor: 0.04892637842974572
  label: back
- name: cube-back-27
  object:
    shape: cube
    mass: 0.042033535030990374
  grasp_force: 1.812076207612285
  sensor_noise: 1.5120340931521663
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.6342201359468507
    onset: 0.5
    duration: 2.008759246879828
    rise: 0.542338758771499
    off_axis_deg: 3.087072650948086
    tremor: 0.04082425997909483
  label: back
- name: cube-back-28
  object:
    shape: cube
    mass: 0.04864017250115546
  grasp_force: 2.130423035663741
  sensor_noise: 0.9144695211427292
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.1839487226820626
    onset: 0.5
    duration: 1.2028652616014066
    rise: 0.28048038507307
    off_axis_deg: 3.835974334471328
    tremor: 0.04295776636574341
  label: back
- name: cube-back-29
  object:
    shape: cube
    mass: 0.06706233317028348
  grasp_force: 2.2743766203521223
  sensor_noise: 1.9312270052999636
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.6863505359228133
    onset: 0.5
    duration: 2.069443830378901
    rise: 0.6779276662810583
    off_axis_deg: 18.77503656959769
    tremor: 0.0018094183109602202
  label: back
- name: cube-back-30
  object:
    shape: cube
    mass: 0.047086313629051524
  grasp_force: 1.9161583308101857
  sensor_noise: 0.6403802795638995
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0414568893924345
    onset: 0.5
    duration: 1.5447524942245943
    rise: 0.5597146838319664
    off_axis_deg: 5.7665597729573115
    tremor: 0.007817252606751203
  label: back
- name: cube-back-31
  object:
    shape: cube
    mass: 0.08445666719428954
  grasp_force: 2.09040345775979
  sensor_noise: 1.4097621359618937
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.71785657855551
    onset: 0.5
    duration: 1.5000698622965551
    rise: 0.22042734936666528
    off_axis_deg: 3.1269329980717275
    tremor: 0.030852627572604065
  label: back
- name: cube-back-32
  object:
    shape: cube
    mass: 0.04119004872819621
  grasp_force: 1.749114798246345
  sensor_noise: 0.8246803699985809
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.8529601451495195
    onset: 0.5
    duration: 1.8679551688174283
    rise: 0.44879009668474923
    off_axis_deg: 6.333168843480266
    tremor: 0.0017171101021753099
  label: back
- name: cube-back-33
  object:
    shape: cube
    mass: 0.08957340080626991
  grasp_force: 1.7371081612241437
  sensor_noise: 0.6394879889933425
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.013461672513434
    onset: 0.5
    duration: 1.8144069719893197
    rise: 0.7779090300438412
    off_axis_deg: 2.6435768323839137
    tremor: 0.030938445853748924
  label: back
- name: cube-back-34
  object:
    shape: cube
    mass: 0.060351693566810416
  grasp_force: 2.2246647208654835
  sensor_noise: 1.12812952597106
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.707220809434345
    onset: 0.5
    duration: 1.4848463582100555
    rise: 0.24922700360937325
    off_axis_deg: 2.334197135620044
    tremor: 0.009053932803713787
  label: back
- name: cube-back-35
  object:
    shape: cube
    mass: 0.06795599446985585
  grasp_force: 1.7552533794134697
  sensor_noise: 1.4476282883041378
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.1283253944726148
    onset: 0.5
    duration: 1.9350262213858525
    rise: 0.5698302746569462
    off_axis_deg: 15.73589521878997
    tremor: 0.07322466148922467
  label: back
- name: cube-back-36
  object:
    shape: cube
    mass: 0.08021839880430863
  grasp_force: 2.115717339401134
  sensor_noise: 0.7456124816797518
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.2622526096736797
    onset: 0.5
    duration: 1.6894562264995372
    rise: 0.21433328838728705
    off_axis_deg: 12.914427311192672
    tremor: 0.0757525333194726
  label: back
- name: cube-back-37
  object:
    shape: cube
    mass: 0.06096306153232574
  grasp_force: 2.1531329459968482
  sensor_noise: 0.5980984480425002
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.10853333948796
    onset: 0.5
    duration: 1.4849458755463019
    rise: 0.29972309935578273
    off_axis_deg: 11.148177601818201
    tremor: 0.03991891618456119
  label: back
- name: cube-back-38
  object:
    shape: cube
    mass: 0.06546781507792465
  grasp_force: 2.045423096203459
  sensor_noise: 1.9499935930817573
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.34988568719362
    onset: 0.5
    duration: 1.3139581118139816
    rise: 0.4748477362916716
    off_axis_deg: 7.711745144601152
    tremor: 0.04483971549139193
  label: back
- name: cube-back-39
  object:
    shape: cube
    mass: 0.07721923333929623
  grasp_force: 1.8500110039592066
  sensor_noise: 1.0989365202298929
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.595403016047796
    onset: 0.5
    duration: 1.9776800751300205
    rise: 0.7682037012414142
    off_axis_deg: 1.3059742103968186
    tremor: 0.004174100611451816
  label: back
- name: cube-back-40
  object:
    shape: cube
    mass: 0.05268390686992388
  grasp_force: 1.7826936655091798
  sensor_noise: 1.9756248939099315
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.4633741167220684
    onset: 0.5
    duration: 1.0425440032982596
    rise: 0.2016482885615985
    off_axis_deg: 12.800211166353533
    tremor: 0.0037226561659887292
  label: back
- name: cube-back-41
  object:
    shape: cube
    mass: 0.04410457813250334
  grasp_force: 1.7479655033648713
  sensor_noise: 0.9076776969543192
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.221794470523415
    onset: 0.5
    duration: 1.5328489499488729
    rise: 0.5458148407979904
    off_axis_deg: 5.6634211313893275
    tremor: 0.06595857151615496
  label: back
- name: cube-back-42
  object:
    shape: cube
    mass: 0.08475690281057936
  grasp_force: 1.7760888490144007
  sensor_noise: 1.7095234020595353
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.7113031342684235
    onset: 0.5
    duration: 1.9376142641819563
    rise: 0.6987506651811688
    off_axis_deg: 3.934872436424759
    tremor: 0.019479416962246605
  label: back
- name: cube-back-43
  object:
    shape: cube
    mass: 0.06964034531971852
  grasp_force: 2.013332016770485
  sensor_noise: 1.2185502730972808
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.8526587057018098
    onset: 0.5
    duration: 1.8696908896720639
    rise: 0.5246846319825254
    off_axis_deg: 5.556968240572166
    tremor: 0.07301466317752882
  label: back
- name: cube-back-44
  object:
    shape: cube
    mass: 0.07090931821537538
  grasp_force: 1.8822104317667507
  sensor_noise: 0.7615758537624502
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.5051892006054093
    onset: 0.5
    duration: 1.7272880309549712
    rise: 0.49112237744961823
    off_axis_deg: 9.969191652458997
    tremor: 0.002956775840055741
  label: back
- name: cube-back-45
  object:
    shape: cube
    mass: 0.08998568612851202
  grasp_force: 1.7310043634716374
  sensor_noise: 1.7413927457888156
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.6959325011502475
    onset: 0.5
    duration: 1.952730514856139
    rise: 0.6876497860500659
    off_axis_deg: 3.2124726821070104
    tremor: 0.03535435291632302
  label: back
- name: cube-back-46
  object:
    shape: cube
    mass: 0.06636595961022823
  grasp_force: 2.079399791889149
  sensor_noise: 1.0717062986060655
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.8156295203913508
    onset: 0.5
    duration: 1.652752397484062
    rise: 0.6054068527814711
    off_axis_deg: 10.866268225747088
    tremor: 0.03421208409715592
  label: back
- name: cube-back-47
  object:
    shape: cube
    mass: 0.04735153904614001
  grasp_force: 2.2794968724575027
  sensor_noise: 1.5369431032047072
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.429842985156586
    onset: 0.5
    duration: 2.161248183792977
    rise: 0.6998210466746155
    off_axis_deg: 16.24894201105685
    tremor: 0.07836049964703087
  label: back
- name: cube-front-0
  object:
    shape: cube
    mass: 0.05184365514338833
  grasp_force: 1.9863016859604454
  sensor_noise: 1.078773491108554
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.0008789346718405
    onset: 0.5
    duration: 1.4386676001873027
    rise: 0.5683369973618222
    off_axis_deg: 9.532331736578293
    tremor: 0.051157754921570674
  label: front
- name: cube-front-1
  object:
    shape: cube
    mass: 0.06304092510947859
  grasp_force: 2.2924636056297722
  sensor_noise: 1.1089831582233471
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.255591300398046
    onset: 0.5
    duration: 1.506572187585645
    rise: 0.37988932546268783
    off_axis_deg: 5.464335653984143
    tremor: 0.022919281957728518
  label: front
- name: cube-front-2
  object:
    shape: cube
    mass: 0.09682934735465432
  grasp_force: 2.277042048895953
  sensor_noise: 1.4693553443644807
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.8454761748759396
    onset: 0.5
    duration: 1.3189994233601343
    rise: 0.36726078600485823
    off_axis_deg: 6.441693748278718
    tremor: 0.043338908776221235
  label: front
- name: cube-front-3
  object:
    shape: cube
    mass: 0.06406864966987275
  grasp_force: 1.910614317580752
  sensor_noise: 1.9612016442297322
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.455114235797671
    onset: 0.5
    duration: 1.1291026773265442
    rise: 0.30212370468784944
    off_axis_deg: 1.8342947426780887
    tremor: 0.016799680400937964
  label: front
- name: cube-front-4
  object:
    shape: cube
    mass: 0.0995011717608679
  grasp_force: 2.1358547835366797
  sensor_noise: 1.8020571434437982
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.7257538106106916
    onset: 0.5
    duration: 1.3376458063872338
    rise: 0.22969027078202994
    off_axis_deg: 8.328398971106987
    tremor: 0.05666038353983773
  label: front
- name: cube-front-5
  object:
    shape: cube
    mass: 0.058499137032134836
  grasp_force: 2.0080806939626146
  sensor_noise: 0.8910870827355746
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.133304700819009
    onset: 0.5
    duration: 1.3453591443338293
    rise: 0.43484244235544517
    off_axis_deg: 5.523742438104071
    tremor: 0.03363247241772323
  label: front
- name: cube-front-6
  object:
    shape: cube
    mass: 0.06836487871168934
  grasp_force: 2.1800023808066107
  sensor_noise: 1.4644251708013991
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.479469574801586
    onset: 0.5
    duration: 1.475638245257005
    rise: 0.5374940399132704
    off_axis_deg: 2.0816607035606993
    tremor: 0.031498017069418835
  label: front
- name: cube-front-7
  object:
    shape: cube
    mass: 0.04823139733343669
  grasp_force: 2.0335886228605196
  sensor_noise: 1.3604649980988273
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.864215978785573
    onset: 0.5
    duration: 1.4685337682477417
    rise: 0.2789561298498141
    off_axis_deg: 8.463639885392823
    tremor: 0.07339854186394465
  label: front
- name: cube-front-8
  object:
    shape: cube
    mass: 0.09135473766300059
  grasp_force: 1.8325814982589201
  sensor_noise: 0.7498747647887285
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.6290075540550824
    onset: 0.5
    duration: 2.0793662708418656
    rise: 0.7493218423488306
    off_axis_deg: 6.250340316242273
    tremor: 0.028894827730601112
  label: front
- name: cube-front-9
  object:
    shape: cube
    mass: 0.07322347875806665
  grasp_force: 2.255578500454002
  sensor_noise: 0.5030852645969297
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.8808471146397956
    onset: 0.5
    duration: 1.373498971238539
    rise: 0.297372400641392
    off_axis_deg: 5.7562083979359535
    tremor: 0.07703165265020331
  label: front
- name: cube-front-10
  object:
    shape: cube
    mass: 0.05584170539945678
  grasp_force: 2.128500174721033
  sensor_noise: 1.9463385036388325
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.837656143682047
    onset: 0.5
    duration: 1.9639043326852457
    rise: 0.6576596337478626
    off_axis_deg: 16.104522136618915
    tremor: 0.021697091913593838
  label: front
- name: cube-front-11
  object:
    shape: cube
    mass: 0.07760120351070549
  grasp_force: 2.18173153642614
  sensor_noise: 1.8323444619452487
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.615585574349984
    onset: 0.5
    duration: 1.6118441515502457
    rise: 0.7435004919248349
    off_axis_deg: 7.528121747557628
    tremor: 0.036511366679233534
  label: front
- name: cube-front-12
  object:
    shape: cube
    mass: 0.09350112423801499
  grasp_force: 1.951552171627918
  sensor_noise: 0.8973681550386958
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.155017111048662
    onset: 0.5
    duration: 1.5584221932089546
    rise: 0.211915263895555
    off_axis_deg: 0.4034187611970319
    tremor: 0.013199514235879013
  label: front
- name: cube-front-13
  object:
    shape: cube
    mass: 0.05865810525079387
  grasp_force: 2.0192066431307123
  sensor_noise: 1.0445649772922205
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.8299105154074575
    onset: 0.5
    duration: 1.9227278970471762
    rise: 0.7295838167538595
    off_axis_deg: 15.55635010275399
    tremor: 0.07436865832751892
  label: front
- name: cube-front-14
  object:
    shape: cube
    mass: 0.09240881640048254
  grasp_force: 1.7813126022444083
  sensor_noise: 1.687700119468384
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.6864142295480145
    onset: 0.5
    duration: 1.4231047309725309
    rise: 0.6052077616988067
    off_axis_deg: 3.3596294191597265
    tremor: 0.059956866098564626
  label: front
- name: cube-front-15
  object:
    shape: cube
    mass: 0.04504028606660648
  grasp_force: 1.8875899549928383
  sensor_noise: 0.8828186574149066
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.43623931670527
    onset: 0.5
    duration: 1.508692306831311
    rise: 0.6476605381391844
    off_axis_deg: 7.408842036322332
    tremor: 0.026146390137494546
  label: front
- name: cube-front-16
  object:
    shape: cube
    mass: 0.08302128203916384
  grasp_force: 1.8920733321192127
  sensor_noise: 1.5404234736380598
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.550931314897886
    onset: 0.5
    duration: 1.836512293120767
    rise: 0.5231566720602554
    off_axis_deg: 8.15837485072773
    tremor: 0.03879276145587555
  label: front
- name: cube-front-17
  object:
    shape: cube
    mass: 0.0682831455919202
  grasp_force: 2.2230214385111147
  sensor_noise: 0.7070542575688188
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.1396482299251613
    onset: 0.5
    duration: 1.559893990024196
    rise: 0.45453800745710865
    off_axis_deg: 11.960569359975608
    tremor: 0.03990744763358794
  label: front
- name: cube-front-18
  object:
    shape: cube
    mass: 0.06482174455971805
  grasp_force: 2.1120877835695975
  sensor_noise: 0.9939836985627005
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.9142333893354975
    onset: 0.5
    duration: 1.4555932532571323
    rise: 0.5641406082014142
    off_axis_deg: 6.52904203009864
    tremor: 0.07557636444788841
  label: front
- name: cube-front-19
  object:
    shape: cube
    mass: 0.09796127725375747
  grasp_force: 2.2954332578813963
  sensor_noise: 0.5637887508324064
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.741103227976839
    onset: 0.5
    duration: 2.1272663693857803
    rise: 0.6959052613471095
    off_axis_deg: 14.298826069612286
    tremor: 0.05404954743103117
  label: front
- name: cube-front-20
  object:
    shape: cube
    mass: 0.08317639698930318
  grasp_force: 2.0449314908882066
  sensor_noise: 1.6826301197649747
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.9037499995649134
    onset: 0.5
    duration: 1.3672020797651059
    rise: 0.501157762280389
    off_axis_deg: 18.16511446604745
    tremor: 0.06039031851224692
  label: front
- name: cube-front-21
  object:
    shape: cube
    mass: 0.05063451614562059
  grasp_force: 2.1934749663940534
  sensor_noise: 0.9505201293862662
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.4246114309947946
    onset: 0.5
    duration: 1.5313071436966088
    rise: 0.5813929832651588
    off_axis_deg: 3.5121752756562308
    tremor: 0.005676024859552609
  label: front
- name: cube-front-22
  object:
    shape: cube
    mass: 0.04446631338367951
  grasp_force: 1.7414541264395493
  sensor_noise: 0.6348781499560574
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.0712333020653833
    onset: 0.5
    duration: 1.5904263837596615
    rise: 0.7004175734000329
    off_axis_deg: 10.499892977656195
    tremor: 0.043410384124327094
  label: front
- name: cube-front-23
  object:
    shape: cube
    mass: 0.06979552209665044
  grasp_force: 1.823891818770158
  sensor_noise: 1.1515968308367956
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.534941911140297
    onset: 0.5
    duration: 1.8753035421801427
    rise: 0.7225138721416284
    off_axis_deg: 18.604847981500317
    tremor: 0.01862411183555331
  label: front
- name: cube-front-24
  object:
    shape: cube
    mass: 0.08353046120837432
  grasp_force: 1.990304800702344
  sensor_noise: 1.6810518699494623
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.1694344594957506
    onset: 0.5
    duration: 1.4736042694515128
    rise: 0.4158041088954709
    off_axis_deg: 17.322984809059236
    tremor: 0.07318543117268698
  label: front
- name: cube-front-25
  object:
    shape: cube
    mass: 0.07790927703124552
  grasp_force: 2.2886121418776924
  sensor_noise: 1.598083522861773
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.5788825994477005
    onset: 0.5
    duration: 1.688588392417223
    rise: 0.6982543591809386
    off_axis_deg: 19.733558606342182
    tremor: 0.031233121867425186
  label: front
- name: cube-front-26
  object:
    shape: cube
    mass: 0.06983275262895111
  grasp_force: 1.808194238997798
  sensor_noise: 1.7322181775049608
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.7573777819393377
    onset: 0.5
    duration: 1.354987492422533
    rise: 0.40213857601471426
    off_axis_deg: 7.027261211102591
    tremor: 0.030739558902632542
  label: front
- name: cube-front-27
  object:
    shape: cube
    mass: 0.05419743963614278
  grasp_force: 1.7210380652415131
  sensor_noise: 1.6553133741458403
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.9049914302251003
    onset: 0.5
    duration: 1.684068753313503
    rise: 0.7702127978340076
    off_axis_deg: 6.9520835071115545
    tremor: 0.006621280130377008
  label: front
- name: cube-front-28
  object:
    shape: cube
    mass: 0.07898397254579438
  grasp_force: 1.9211315115197658
  sensor_noise: 1.3437178314002205
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.446317315575797
    onset: 0.5
    duration: 2.1886837931518643
    rise: 0.7435099918189794
    off_axis_deg: 18.701154335427816
    tremor: 0.047185548806919865
  label: front
- name: cube-front-29
  object:
    shape: cube
    mass: 0.07013801715177703
  grasp_force: 1.7225690993822418
  sensor_noise: 0.6536619670701174
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.424033218444644
    onset: 0.5
    duration: 1.6171982294229703
    rise: 0.5143540369247579
    off_axis_deg: 0.07458724572775743
    tremor: 0.016984248495613592
  label: front
- name: cube-front-30
  object:
    shape: cube
    mass: 0.08559822509318613
  grasp_force: 1.7950507931178667
  sensor_noise: 0.7993645027331034
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.437133506245874
    onset: 0.5
    duration: 1.7568055268615892
    rise: 0.371321638522069
    off_axis_deg: 4.377896748558372
    tremor: 0.04795742990251661
  label: front
- name: cube-front-31
  object:
    shape: cube
    mass: 0.07179643678880107
  grasp_force: 1.9669185238856888
  sensor_noise: 1.3706307854836695
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.869952226713842
    onset: 0.5
    duration: 1.836535019759088
    rise: 0.6884711141434896
    off_axis_deg: 1.958411222922567
    tremor: 0.041059004405496355
  label: front
- name: cube-front-32
  object:
    shape: cube
    mass: 0.08746047143921608
  grasp_force: 2.299135334391022
  sensor_noise: 1.2135395811286758
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.3180143276687755
    onset: 0.5
    duration: 1.438188478787308
    rise: 0.37796204041985404
    off_axis_deg: 2.340047782391199
    tremor: 0.04195988576243963
  label: front
- name: cube-front-33
  object:
    shape: cube
    mass: 0.08794814146035271
  grasp_force: 2.234676372423875
  sensor_noise: 1.9671667815506204
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.006660710326097
    onset: 0.5
    duration: 1.2982093151975544
    rise: 0.42063477371513786
    off_axis_deg: 8.724638345988184
    tremor: 0.06456217281976435
  label: front
- name: cube-front-34
  object:
    shape: cube
    mass: 0.05407868725747106
  grasp_force: 2.209739898839759
  sensor_noise: 1.5676055267280167
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.5270061565571824
    onset: 0.5
    duration: 1.6943502202710818
    rise: 0.32056569231562615
    off_axis_deg: 18.657407322419473
    tremor: 0.012977181095727009
  label: front
- name: cube-front-35
  object:
    shape: cube
    mass: 0.08932091161934955
  grasp_force: 2.165509452699035
  sensor_noise: 0.8655824609623806
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.828336129009009
    onset: 0.5
    duration: 1.4301600869731352
    rise: 0.3767488464008859
    off_axis_deg: 5.779522105008866
    tremor: 0.057600889536377355
  label: front
- name: cube-front-36
  object:
    shape: cube
    mass: 0.047974360627597176
  grasp_force: 1.9899015899731367
  sensor_noise: 1.037199689356422
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.4130005754020227
    onset: 0.5
    duration: 1.7744670235077473
    rise: 0.5263918057774131
    off_axis_deg: 8.647981163776064
    tremor: 0.07095459270032109
  label: front
- name: cube-front-37
  object:
    shape: cube
    mass: 0.09014056554183755
  grasp_force: 2.2600146712352216
  sensor_noise: 1.1688584624348726
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.722783147145092
    onset: 0.5
    duration: 1.6331994768560358
    rise: 0.6380515486845815
    off_axis_deg: 13.037728942345082
    tremor: 0.07567897260085045
  label: front
- name: cube-front-38
  object:
    shape: cube
    mass: 0.08825847285431179
  grasp_force: 1.8711210646232104
  sensor_noise: 0.8421586345423058
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.82051391774716
    onset: 0.5
    duration: 2.0675084990913204
    rise: 0.6629872767129603
    off_axis_deg: 2.9272322191778866
    tremor: 0.06893433889223306
  label: front
- name: cube-front-39
  object:
    shape: cube
    mass: 0.06595752715952495
  grasp_force: 1.8640072870355324
  sensor_noise: 1.0148669937389432
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.824128500078649
    onset: 0.5
    duration: 1.6547245672437314
    rise: 0.7961023424076465
    off_axis_deg: 6.303769354341789
    tremor: 0.05756632197251745
  label: front
- name: cube-front-40
  object:
    shape: cube
    mass: 0.04211950789649734
  grasp_force: 1.7215541926622977
  sensor_noise: 0.5673354401327486
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.33492975864394
    onset: 0.5
    duration: 1.744184782894769
    rise: 0.7210668999547107
    off_axis_deg: 15.866876421003013
    tremor: 0.025485303318128177
  label: front
- name: cube-front-41
  object:
    shape: cube
    mass: 0.08430585133571342
  grasp_force: 1.9216044370419318
  sensor_noise: 0.946278970068748
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.672148970427231
    onset: 0.5
    duration: 1.2848437109923685
    rise: 0.4323359085772025
    off_axis_deg: 17.42402893007497
    tremor: 0.06947065438116412
  label: front
- name: cube-front-42
  object:
    shape: cube
    mass: 0.06764928057181005
  grasp_force: 2.113025735434695
  sensor_noise: 1.7939744243935596
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.8472413137030377
    onset: 0.5
    duration: 1.7627880196141708
    rise: 0.43443402553857735
    off_axis_deg: 1.561492200611736
    tremor: 0.011052965826183704
  label: front
- name: cube-front-43
  object:
    shape: cube
    mass: 0.08501979894913833
  grasp_force: 2.123389362428599
  sensor_noise: 0.7779012229702877
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.203604683929583
    onset: 0.5
    duration: 1.7289596238110163
    rise: 0.6960391537734056
    off_axis_deg: 6.805639981806085
    tremor: 0.008845759466740386
  label: front
- name: cube-front-44
  object:
    shape: cube
    mass: 0.06672898935843413
  grasp_force: 1.7658567560471765
  sensor_noise: 1.315110712882671
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.327764570834767
    onset: 0.5
    duration: 1.4249039708187965
    rise: 0.5747499901226464
    off_axis_deg: 12.433408939967816
    tremor: 0.06017719449242383
  label: front
- name: cube-front-45
  object:
    shape: cube
    mass: 0.04851119246820566
  grasp_force: 2.0570460775198613
  sensor_noise: 1.7285832128580525
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.653659683186268
    onset: 0.5
    duration: 1.7965115218176317
    rise: 0.3161716648278219
    off_axis_deg: 14.232891123464578
    tremor: 0.06976286144197304
  label: front
- name: cube-front-46
  object:
    shape: cube
    mass: 0.056306962812163915
  grasp_force: 2.0989810322218236
  sensor_noise: 1.8892163816868655
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.283298145289702
    onset: 0.5
    duration: 1.1926836293885341
    rise: 0.22683741244751376
    off_axis_deg: 16.022262238593676
    tremor: 0.05139356321967914
  label: front
- name: cube-front-47
  object:
    shape: cube
    mass: 0.08809267623829292
  grasp_force: 1.9405969881721346
  sensor_noise: 1.1753240712688464
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.2849348024501466
    onset: 0.5
    duration: 1.6639189038657005
    rise: 0.7545783951038891
    off_axis_deg: 19.456648210224785
    tremor: 0.07306010453420132
  label: front
- name: cube-up-0
  object:
    shape: cube
    mass: 0.048812083256336895
  grasp_force: 2.2840755302071347
  sensor_noise: 0.8981831472781665
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.619100910321034
    onset: 0.5
    duration: 1.5518861753128503
    rise: 0.7352641197615812
    off_axis_deg: 0.19423269936288845
    tremor: 0.0261595889042263
  label: up
- name: cube-up-1
  object:
    shape: cube
    mass: 0.09587070864133135
  grasp_force: 2.1748062130098536
  sensor_noise: 1.0802764676901937
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.2302473211680303
    onset: 0.5
    duration: 1.7579986701156003
    rise: 0.7148064882927241
    off_axis_deg: 3.809566436774996
    tremor: 0.0767640883541526
  label: up
- name: cube-up-2
  object:
    shape: cube
    mass: 0.08821783799221039
  grasp_force: 1.9774548832464531
  sensor_noise: 0.8964148558825681
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.5872798622395203
    onset: 0.5
    duration: 1.7270816554440156
    rise: 0.7795877603172219
    off_axis_deg: 8.493127627673957
    tremor: 0.05752973682008945
  label: up
- name: cube-up-3
  object:
    shape: cube
    mass: 0.08624108793898426
  grasp_force: 1.7653913312818965
  sensor_noise: 1.9188961513306428
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.2499830482622731
    onset: 0.5
    duration: 1.990947957931207
    rise: 0.604742451569895
    off_axis_deg: 19.438074737884513
    tremor: 0.06701981138163739
  label: up
- name: cube-up-4
  object:
    shape: cube
    mass: 0.04058709275766753
  grasp_force: 1.9838533449074327
  sensor_noise: 1.3837606609391297
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.0110419416592764
    onset: 0.5
    duration: 1.5869258869892575
    rise: 0.7327992162215771
    off_axis_deg: 18.67051010072072
    tremor: 0.07613886382530913
  label: up
- name: cube-up-5
  object:
    shape: cube
    mass: 0.06916973290083858
  grasp_force: 1.7320656418899978
  sensor_noise: 1.7583360187470107
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.884936319203684
    onset: 0.5
    duration: 1.4501231920407918
    rise: 0.6450036058646123
    off_axis_deg: 8.709888990401938
    tremor: 0.02270419189058963
  label: up
- name: cube-up-6
  object:
    shape: cube
    mass: 0.046462305740999875
  grasp_force: 2.141080761603858
  sensor_noise: 1.0118223745655963
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.5345072229056198
    onset: 0.5
    duration: 1.5875816915320848
    rise: 0.2233814834726948
    off_axis_deg: 12.117420359787602
    tremor: 0.01720405001388918
  label: up
- name: cube-up-7
  object:
    shape: cube
    mass: 0.08176253368010641
  grasp_force: 1.7782428762276623
  sensor_noise: 1.5097816362529681
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.022102926130383
    onset: 0.5
    duration: 1.751084984877763
    rise: 0.5930241532536168
    off_axis_deg: 14.52630863865341
    tremor: 0.06068269916985166
  label: up
- name: cube-up-8
  object:
    shape: cube
    mass: 0.08234250035362409
  grasp_force: 2.2310273683225508
  sensor_noise: 1.634311760708471
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.659228014328456
    onset: 0.5
    duration: 1.577106630682096
    rise: 0.7531939400164878
    off_axis_deg: 3.62006830014433
    tremor: 0.023022582510884702
  label: up
- name: cube-up-9
  object:
    shape: cube
    mass: 0.04250749682819949
  grasp_force: 1.764895725113629
  sensor_noise: 1.2781686816993567
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.1421405395832047
    onset: 0.5
    duration: 1.6705222985191823
    rise: 0.35149362987913335
    off_axis_deg: 17.09359268627194
    tremor: 0.06896318465872257
  label: up
- name: cube-up-10
  object:
    shape: cube
    mass: 0.06223729584415333
  grasp_force: 2.125778043984269
  sensor_noise: 1.7784569493692872
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.8022146698884978
    onset: 0.5
    duration: 1.5441467292032347
    rise: 0.29057452403668804
    off_axis_deg: 5.311007198408411
    tremor: 0.01541417230440609
  label: up
- name: cube-up-11
  object:
    shape: cube
    mass: 0.06205121363935438
  grasp_force: 1.7095899483033392
  sensor_noise: 1.1574789146911724
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.97884099359799
    onset: 0.5
    duration: 1.1806415059291395
    rise: 0.22836196532620273
    off_axis_deg: 6.588904677569127
    tremor: 0.010031196518618923
  label: up
- name: cube-up-12
  object:
    shape: cube
    mass: 0.0682717849854674
  grasp_force: 2.1127139859948025
  sensor_noise: 1.008393385256288
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.439067515553443
    onset: 0.5
    duration: 1.7705265260745056
    rise: 0.7563159312714498
    off_axis_deg: 0.7780080704428616
    tremor: 0.0614553360615379
  label: up
- name: cube-up-13
  object:
    shape: cube
    mass: 0.054400738774305395
  grasp_force: 1.8992966243472509
  sensor_noise: 1.3690028395202527
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.1987102664479674
    onset: 0.5
    duration: 1.927293908179094
    rise: 0.7993278061322979
    off_axis_deg: 12.549017657261674
    tremor: 0.05466979033255036
  label: up
- name: cube-up-14
  object:
    shape: cube
    mass: 0.05272997100698803
  grasp_force: 2.0571930485013548
  sensor_noise: 1.3161596643597446
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.459987900132996
    onset: 0.5
    duration: 1.4835540788403794
    rise: 0.5951479176845654
    off_axis_deg: 19.510549808319148
    tremor: 0.06570412516362989
  label: up
- name: cube-up-15
  object:
    shape: cube
    mass: 0.08965343890572999
  grasp_force: 2.260462644860544
  sensor_noise: 1.9409716400268713
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.01626870494743
    onset: 0.5
    duration: 1.6852265840488228
    rise: 0.43609251925995945
    off_axis_deg: 11.197005389227424
    tremor: 0.0543478706657227
  label: up
- name: cube-up-16
  object:
    shape: cube
    mass: 0.05916600706747137
  grasp_force: 2.217307230761225
  sensor_noise: 1.1105334923113674
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.0439234040554402
    onset: 0.5
    duration: 1.5363397450723848
    rise: 0.28890721262627106
    off_axis_deg: 4.6326337792985095
    tremor: 0.07648524479265556
  label: up
- name: cube-up-17
  object:
    shape: cube
    mass: 0.051700267444726486
  grasp_force: 1.8897076448309957
  sensor_noise: 1.976197525600141
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.688098395824002
    onset: 0.5
    duration: 1.8589191438543256
    rise: 0.5119127721742571
    off_axis_deg: 2.379313869389299
    tremor: 0.017278674958434256
  label: up
- name: cube-up-18
  object:
    shape: cube
    mass: 0.06323065344443203
  grasp_force: 2.2285737504336556
  sensor_noise: 1.0009824235178475
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.923061928077297
    onset: 0.5
    duration: 1.5051778961043585
    rise: 0.4778492231325945
    off_axis_deg: 15.729705689664286
    tremor: 0.004386138205294499
  label: up
- name: cube-up-19
  object:
    shape: cube
    mass: 0.053554609674825754
  grasp_force: 2.195051124255553
  sensor_noise: 1.4245125551062976
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.4780318550514875
    onset: 0.5
    duration: 1.3981926016253001
    rise: 0.507094897870298
    off_axis_deg: 9.135686184067291
    tremor: 0.07896755806498962
  label: up
- name: cube-up-20
  object:
    shape: cube
    mass: 0.07570530848573712
  grasp_force: 2.045947610444955
  sensor_noise: 1.9851778774345263
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.996797273113833
    onset: 0.5
    duration: 2.1987853658463754
    rise: 0.731242028153237
    off_axis_deg: 13.349937034771964
    tremor: 0.024424975492836492
  label: up
- name: cube-up-21
  object:
    shape: cube
    mass: 0.0776885906816294
  grasp_force: 1.908925901488264
  sensor_noise: 1.7161542961878695
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.850185333914122
    onset: 0.5
    duration: 1.6709234921482732
    rise: 0.2823802766454529
    off_axis_deg: 9.090241729104097
    tremor: 0.04808142795359047
  label: up
- name: cube-up-22
  object:
    shape: cube
    mass: 0.04589697627908098
  grasp_force: 1.871062990073867
  sensor_noise: 1.9317278430315756
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.4597566748998045
    onset: 0.5
    duration: 1.7559805503755723
    rise: 0.5941637271994951
    off_axis_deg: 15.497371562669684
    tremor: 0.06299762799574912
  label: up
- name: cube-up-23
  object:
    shape: cube
    mass: 0.08967807633874374
  grasp_force: 1.8737856072785284
  sensor_noise: 0.857458908197136
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.1088025895022198
    onset: 0.5
    duration: 1.778525815548199
    rise: 0.5831050894995562
    off_axis_deg: 4.292298364081075
    tremor: 0.02548993025323205
  label: up
- name: cube-up-24
  object:
    shape: cube
    mass: 0.08512319083397704
  grasp_force: 1.9149939543233228
  sensor_noise: 1.6362283259246482
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.8034647188182795
    onset: 0.5
    duration: 1.1736379247779585
    rise: 0.2279867976957369
    off_axis_deg: 9.564152661017115
    tremor: 0.07367082025857695
  label: up
- name: cube-up-25
  object:
    shape: cube
    mass: 0.05520878095831334
  grasp_force: 1.836430563549578
  sensor_noise: 1.9784610588985352
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.128984788876471
    onset: 0.5
    duration: 1.585373461873684
    rise: 0.7426581003324055
    off_axis_deg: 12.093374164176943
    tremor: 0.02012625500613651
  label: up
- name: cube-up-26
  object:
    shape: cube
    mass: 0.052840628554298934
  grasp_force: 2.259285822003599
  sensor_noise: 1.4291348633259473
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.2506354343426547
    onset: 0.5
    duration: 1.5265586940082583
    rise: 0.46642371498615093
    off_axis_deg: 17.27966299522344
    tremor: 0.024214102609975762
  label: up
- name: cube-up-27
  object:
    shape: cube
    mass: 0.05936765638413052
  grasp_force: 2.0641136400868474
  sensor_noise: 0.8782110179307898
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.074730135288718
    onset: 0.5
    duration: 1.5348325013438502
    rise: 0.5341608576857511
    off_axis_deg: 9.455017415895906
    tremor: 0.04610138693074358
  label: up
- name: cube-up-28
  object:
    shape: cube
    mass: 0.061799883486716445
  grasp_force: 1.8341710247327625
  sensor_noise: 0.6716028005262475
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.749716871483496
    onset: 0.5
    duration: 1.3524266170102508
    rise: 0.5392902752550366
    off_axis_deg: 17.313269237402913
    tremor: 0.07699784881944355
  label: up
- name: cube-up-29
  object:
    shape: cube
    mass: 0.07253959008904884
  grasp_force: 2.280730075068729
  sensor_noise: 1.5571736547762558
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.8547000715799773
    onset: 0.5
    duration: 1.653614429671193
    rise: 0.5271351248176098
    off_axis_deg: 13.639934541482571
    tremor: 0.018760429502076025
  label: up
- name: cube-up-30
  object:
    shape: cube
    mass: 0.08292406747021612
  grasp_force: 1.9945938422164844
  sensor_noise: 1.5119933278072826
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.933814727168123
    onset: 0.5
    duration: 1.846774913170058
    rise: 0.7645170502473442
    off_axis_deg: 5.503202579504465
    tremor: 0.0042141131773705265
  label: up
- name: cube-up-31
  object:
    shape: cube
    mass: 0.07732538243097059
  grasp_force: 2.077112009004513
  sensor_noise: 1.9991162752118101
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.5844258504351396
    onset: 0.5
    duration: 1.9914272457800024
    rise: 0.5606161422428944
    off_axis_deg: 0.30768642388873335
    tremor: 0.024216557539485387
  label: up
- name: cube-up-32
  object:
    shape: cube
    mass: 0.08511574283285603
  grasp_force: 1.7968922081130043
  sensor_noise: 1.0418539627691876
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.378698597380517
    onset: 0.5
    duration: 1.6795106781888829
    rise: 0.7094381819348141
    off_axis_deg: 17.811765365616992
    tremor: 0.00619337642196955
  label: up
- name: cube-up-33
  object:
    shape: cube
    mass: 0.09140150843684314
  grasp_force: 1.889230770438484
  sensor_noise: 0.8116770757318561
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.9336724590102596
    onset: 0.5
    duration: 1.9680151489156725
    rise: 0.49272725783586935
    off_axis_deg: 15.050093990802045
    tremor: 0.036809794683964434
  label: up
- name: cube-up-34
  object:
    shape: cube
    mass: 0.07356689076266416
  grasp_force: 1.8910209602783907
  sensor_noise: 1.9740823885015961
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.5427577079188035
    onset: 0.5
    duration: 1.6908173118514032
    rise: 0.43156328187074394
    off_axis_deg: 18.322881448731607
    tremor: 0.028365412854436948
  label: up
- name: cube-up-35
  object:
    shape: cube
    mass: 0.06500178559627508
  grasp_force: 1.9215961778574528
  sensor_noise: 1.740564227302079
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.298277328814596
    onset: 0.5
    duration: 1.8878685499423935
    rise: 0.7718736591747819
    off_axis_deg: 16.581934548561186
    tremor: 0.05841490951783037
  label: up
- name: cube-up-36
  object:
    shape: cube
    mass: 0.07114799425901132
  grasp_force: 1.810097005758164
  sensor_noise: 0.8568064001697079
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.7949576279013306
    onset: 0.5
    duration: 1.8145007423784534
    rise: 0.6222585531451055
    off_axis_deg: 16.08377415039189
    tremor: 0.0523118461899329
  label: up
- name: cube-up-37
  object:
    shape: cube
    mass: 0.07658534303114797
  grasp_force: 1.854640018023067
  sensor_noise: 0.679903952919749
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.1853603742735315
    onset: 0.5
    duration: 1.1825796322196713
    rise: 0.2203459098480609
    off_axis_deg: 11.15365358210543
    tremor: 0.03389442089274557
  label: up
- name: cube-up-38
  object:
    shape: cube
    mass: 0.052245935850191966
  grasp_force: 1.8816122832066795
  sensor_noise: 1.1918769361317894
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.623716595586517
    onset: 0.5
    duration: 1.507999209533316
    rise: 0.6793653379424937
    off_axis_deg: 9.630379921330654
    tremor: 0.014879771268952631
  label: up
- name: cube-up-39
  object:
    shape: cube
    mass: 0.09128997206285637
  grasp_force: 2.2309425402604095
  sensor_noise: 1.3319970666697114
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.747124010064976
    onset: 0.5
    duration: 2.013629232989078
    rise: 0.6418448254895583
    off_axis_deg: 5.576314886582394
    tremor: 0.018343065130820745
  label: up
- name: cube-up-40
  object:
    shape: cube
    mass: 0.08477854333683738
  grasp_force: 2.2754491556563052
  sensor_noise: 0.8447267342560343
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.1768780501274483
    onset: 0.5
    duration: 1.6021551465005097
    rise: 0.5406643901239339
    off_axis_deg: 15.004755734708121
    tremor: 0.010541307814067062
  label: up
- name: cube-up-41
  object:
    shape: cube
    mass: 0.062306624429685535
  grasp_force: 1.958640337155444
  sensor_noise: 1.9294996689670232
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.8438355144934033
    onset: 0.5
    duration: 2.1104360747500954
    rise: 0.6105822742279332
    off_axis_deg: 4.535574100592516
    tremor: 0.0482821305923353
  label: up
- name: cube-up-42
  object:
    shape: cube
    mass: 0.04645970174574312
  grasp_force: 1.7974980044951714
  sensor_noise: 1.5441917614607372
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.543190358386941
    onset: 0.5
    duration: 1.901438082799546
    rise: 0.6955900566062113
    off_axis_deg: 15.81261452591704
    tremor: 0.07649899369213788
  label: up
- name: cube-up-43
  object:
    shape: cube
    mass: 0.09553133039513101
  grasp_force: 2.1852662040975903
  sensor_noise: 1.1481768567457749
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.9353292492749365
    onset: 0.5
    duration: 2.092634479511551
    rise: 0.6598004048017748
    off_axis_deg: 5.594686083191236
    tremor: 0.07843077689484808
  label: up
- name: cube-up-44
  object:
    shape: cube
    mass: 0.05810099529774648
  grasp_force: 1.8584499660521299
  sensor_noise: 1.0044911630575561
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.800802573882398
    onset: 0.5
    duration: 1.4756913715052167
    rise: 0.49108513708332857
    off_axis_deg: 17.684731367681618
    tremor: 0.0745055852574461
  label: up
- name: cube-up-45
  object:
    shape: cube
    mass: 0.04932279295674633
  grasp_force: 1.9648107358556115
  sensor_noise: 1.129769612812721
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.641655796991905
    onset: 0.5
    duration: 1.782602642519866
    rise: 0.6969734695720295
    off_axis_deg: 15.77391585941886
    tremor: 0.04841207910668225
  label: up
- name: cube-up-46
  object:
    shape: cube
    mass: 0.0525616657747804
  grasp_force: 2.1755768936319773
  sensor_noise: 1.1984562747234326
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.6609147611401083
    onset: 0.5
    duration: 1.6379725751183276
    rise: 0.7321703001355806
    off_axis_deg: 15.133513930827645
    tremor: 0.04649646022844909
  label: up
- name: cube-up-47
  object:
    shape: cube
    mass: 0.07249476748842593
  grasp_force: 1.951842532855491
  sensor_noise: 1.49433536714351
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.015334249908337
    onset: 0.5
    duration: 1.6928285761058288
    rise: 0.23797387293516448
    off_axis_deg: 4.0973427443511845
    tremor: 0.010961071511249365
  label: up
- name: cube-down-0
  object:
    shape: cube
    mass: 0.0646312206711391
  grasp_force: 2.0117062651666293
  sensor_noise: 1.0647887518619956
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.6986725092353994
    onset: 0.5
    duration: 1.8453096157268167
    rise: 0.49036461773946877
    off_axis_deg: 1.0318297376951624
    tremor: 0.030536977126675177
  label: down
- name: cube-down-1
  object:
    shape: cube
    mass: 0.07715385496059693
  grasp_force: 1.7125493962800962
  sensor_noise: 1.9237941287081959
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.940014697444599
    onset: 0.5
    duration: 1.698312597326786
    rise: 0.5844925859973527
    off_axis_deg: 2.945153638796676
    tremor: 0.005300400246825854
  label: down
- name: cube-down-2
  object:
    shape: cube
    mass: 0.08085800244292812
  grasp_force: 2.2543916836934144
  sensor_noise: 1.688552752816985
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.155873927776351
    onset: 0.5
    duration: 1.3717335496165288
    rise: 0.21287260095293062
    off_axis_deg: 11.465282512297758
    tremor: 0.04850771230950723
  label: down
- name: cube-down-3
  object:
    shape: cube
    mass: 0.09256148952663866
  grasp_force: 2.2387194728766167
  sensor_noise: 1.9839416463392234
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.8741754976219305
    onset: 0.5
    duration: 1.8957222879470288
    rise: 0.4001817688901712
    off_axis_deg: 14.007255903241038
    tremor: 0.004594793201813987
  label: down
- name: cube-down-4
  object:
    shape: cube
    mass: 0.09457309556430249
  grasp_force: 2.0700036420137677
  sensor_noise: 0.790568377651288
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.3106371684344498
    onset: 0.5
    duration: 1.6655739437153394
    rise: 0.4086374328347112
    off_axis_deg: 8.2145695076275
    tremor: 0.059548727675695655
  label: down
- name: cube-down-5
  object:
    shape: cube
    mass: 0.07196959154349386
  grasp_force: 2.2848546837135277
  sensor_noise: 1.780244094574081
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.4123507656485224
    onset: 0.5
    duration: 1.6875286410999473
    rise: 0.2900579259770816
    off_axis_deg: 12.154613449154565
    tremor: 0.07809788531683423
  label: down
- name: cube-down-6
  object:
    shape: cube
    mass: 0.06615008676775715
  grasp_force: 1.807579023996
  sensor_noise: 0.5554825195629104
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.3340717174677073
    onset: 0.5
    duration: 1.9118830399042714
    rise: 0.6611508330261849
    off_axis_deg: 11.270871336747593
    tremor: 0.05916546563215432
  label: down
- name: cube-down-7
  object:
    shape: cube
    mass: 0.09663347578012049
  grasp_force: 1.8419128942304999
  sensor_noise: 1.223906139043925
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.8094326743671272
    onset: 0.5
    duration: 1.5153453776826529
    rise: 0.6509372412376759
    off_axis_deg: 2.7604597321374347
    tremor: 0.07453503886224927
  label: down
- name: cube-down-8
  object:
    shape: cube
    mass: 0.08736551218091204
  grasp_force: 1.8202465104493046
  sensor_noise: 0.5238345947539832
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.2876275203630736
    onset: 0.5
    duration: 1.5422596366165662
    rise: 0.5826914070037841
    off_axis_deg: 3.9911127458761597
    tremor: 0.03777802908643277
  label: down
- name: cube-down-9
  object:
    shape: cube
    mass: 0.06053508723942279
  grasp_force: 2.264130375133682
  sensor_noise: 1.3488312160924048
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.698554661058262
    onset: 0.5
    duration: 2.170168429857123
    rise: 0.7400756868187282
    off_axis_deg: 9.966909810574665
    tremor: 0.046663165175352496
  label: down
- name: cube-down-10
  object:
    shape: cube
    mass: 0.07205553410342191
  grasp_force: 1.7121580884423973
  sensor_noise: 1.9196150865350847
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.213823642343254
    onset: 0.5
    duration: 1.568507711613867
    rise: 0.29065421186168033
    off_axis_deg: 15.726122263241715
    tremor: 0.043377854368867624
  label: down
- name: cube-down-11
  object:
    shape: cube
    mass: 0.07834665274180838
  grasp_force: 2.1962656156995597
  sensor_noise: 1.465292535289423
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.416208224201775
    onset: 0.5
    duration: 1.451493256163971
    rise: 0.6001050893230981
    off_axis_deg: 10.37042101618316
    tremor: 0.0021241619008993506
  label: down
- name: cube-down-12
  object:
    shape: cube
    mass: 0.04908317028058777
  grasp_force: 1.7171038485301757
  sensor_noise: 1.7993622447768318
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.0845248293853054
    onset: 0.5
    duration: 1.748923487394007
    rise: 0.39784293080164346
    off_axis_deg: 13.7779364949957
    tremor: 0.07410516483964863
  label: down
- name: cube-down-13
  object:
    shape: cube
    mass: 0.06938822132337949
  grasp_force: 2.1214626890206363
  sensor_noise: 1.8016320033365063
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.879420635498887
    onset: 0.5
    duration: 1.125914194706279
    rise: 0.264318213823129
    off_axis_deg: 11.139287242685079
    tremor: 0.02506826771469177
  label: down
- name: cube-down-14
  object:
    shape: cube
    mass: 0.09042989638911894
  grasp_force: 1.981028521701705
  sensor_noise: 0.7443429510316101
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.703461986754223
    onset: 0.5
    duration: 1.5378253506194328
    rise: 0.7240274810882208
    off_axis_deg: 5.373777171740192
    tremor: 0.030647953744800116
  label: down
- name: cube-down-15
  object:
    shape: cube
    mass: 0.04157465924408934
  grasp_force: 1.7840669211149192
  sensor_noise: 0.9447633031810654
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.750317857686594
    onset: 0.5
    duration: 1.4108824471798629
    rise: 0.402549977095047
    off_axis_deg: 6.4133648253880775
    tremor: 0.036966301985972436
  label: down
- name: cube-down-16
  object:
    shape: cube
    mass: 0.06111596477861726
  grasp_force: 2.1498715686599845
  sensor_noise: 1.671606222373697
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.6483688476512826
    onset: 0.5
    duration: 1.0818729790332462
    rise: 0.21059957830823406
    off_axis_deg: 7.057374013171492
    tremor: 0.028500844269428553
  label: down
- name: cube-down-17
  object:
    shape: cube
    mass: 0.08495758572676015
  grasp_force: 2.137712075404596
  sensor_noise: 1.8236220988420886
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.3821365612035814
    onset: 0.5
    duration: 2.1058320532284442
    rise: 0.6097988121853817
    off_axis_deg: 12.83933430137404
    tremor: 0.03115774065653202
  label: down
- name: cube-down-18
  object:
    shape: cube
    mass: 0.0582860287032964
  grasp_force: 1.721450801534658
  sensor_noise: 1.916207573152902
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.5082978961540565
    onset: 0.5
    duration: 2.0641022482184015
    rise: 0.651583762031261
    off_axis_deg: 15.258470605157179
    tremor: 0.037213869316855316
  label: down
- name: cube-down-19
  object:
    shape: cube
    mass: 0.09734700068879448
  grasp_force: 2.2354397150576446
  sensor_noise: 1.16906933397172
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.6067834001152557
    onset: 0.5
    duration: 1.3278909510631456
    rise: 0.4562059613107875
    off_axis_deg: 7.144211716652229
    tremor: 0.01716770578123377
  label: down
- name: cube-down-20
  object:
    shape: cube
    mass: 0.044116292521554704
  grasp_force: 2.1412878454145403
  sensor_noise: 1.9417634400846095
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.62972991229018
    onset: 0.5
    duration: 2.0216898875914957
    rise: 0.6124330286852262
    off_axis_deg: 12.921087383400483
    tremor: 0.04180903292197578
  label: down
- name: cube-down-21
  object:
    shape: cube
    mass: 0.06147408354806924
  grasp_force: 1.9969857053433768
  sensor_noise: 0.9818779272522482
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.981308020553179
    onset: 0.5
    duration: 1.5660502621970707
    rise: 0.30324000639080406
    off_axis_deg: 11.706302401078478
    tremor: 0.059025823443065714
  label: down
- name: cube-down-22
  object:
    shape: cube
    mass: 0.06015821580093564
  grasp_force: 1.7000576243359973
  sensor_noise: 0.8189892855643897
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.212419468041564
    onset: 0.5
    duration: 1.4464332856060003
    rise: 0.373817224862685
    off_axis_deg: 13.153437604855089
    tremor: 0.017915433486565303
  label: down
- name: cube-down-23
  object:
    shape: cube
    mass: 0.06808103707774615
  grasp_force: 1.701347686723924
  sensor_noise: 1.529450596734624
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.434630483875731
    onset: 0.5
    duration: 2.1314936384139487
    rise: 0.7192152590547045
    off_axis_deg: 3.9226397988287176
    tremor: 0.07851370309040337
  label: down
- name: cube-down-24
  object:
    shape: cube
    mass: 0.07308220333227497
  grasp_force: 1.8113478742897295
  sensor_noise: 0.6365810936823745
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.547869343959289
    onset: 0.5
    duration: 1.4825969681717215
    rise: 0.24258540628937944
    off_axis_deg: 15.735156306092048
    tremor: 0.05268919023488051
  label: down
- name: cube-down-25
  object:
    shape: cube
    mass: 0.07116421638413595
  grasp_force: 1.7976929874831897
  sensor_noise: 1.6017107705686209
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.6412225304902788
    onset: 0.5
    duration: 1.118153915949748
    rise: 0.2024364675051557
    off_axis_deg: 3.17625000988224
    tremor: 0.07248735858576139
  label: down
- name: cube-down-26
  object:
    shape: cube
    mass: 0.09563612792383394
  grasp_force: 2.1321712486258795
  sensor_noise: 0.8429199124276793
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.384793044295989
    onset: 0.5
    duration: 1.3639490071138076
    rise: 0.48162582345110694
    off_axis_deg: 4.736322873199992
    tremor: 0.004637509773854402
  label: down
- name: cube-down-27
  object:
    shape: cube
    mass: 0.09833793634704079
  grasp_force: 1.8417771098998132
  sensor_noise: 1.080695454995075
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.6050243835920557
    onset: 0.5
    duration: 1.5417383499692845
    rise: 0.34796782308770263
    off_axis_deg: 15.313315901972098
    tremor: 0.0009133585989285287
  label: down
- name: cube-down-28
  object:
    shape: cube
    mass: 0.052280521072834964
  grasp_force: 2.059242637093778
  sensor_noise: 1.364850395222033
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.3221874583014324
    onset: 0.5
    duration: 1.7544698790246147
    rise: 0.6946631338552517
    off_axis_deg: 8.075122788040003
    tremor: 0.0410421537422807
  label: down
- name: cube-down-29
  object:
    shape: cube
    mass: 0.061085753153737175
  grasp_force: 2.1408018748683433
  sensor_noise: 0.6564690041648445
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.253987862777475
    onset: 0.5
    duration: 1.098933780113177
    rise: 0.23637592926396295
    off_axis_deg: 7.848226214904264
    tremor: 0.046274434902093084
  label: down
- name: cube-down-30
  object:
    shape: cube
    mass: 0.04505137801518293
  grasp_force: 1.975877533564978
  sensor_noise: 1.3329764576419287
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.1208108455372332
    onset: 0.5
    duration: 1.8799875758611837
    rise: 0.5387235717257017
    off_axis_deg: 14.439888241534662
    tremor: 0.023760894277983925
  label: down
- name: cube-down-31
  object:
    shape: cube
    mass: 0.06828072582721867
  grasp_force: 2.143509127669245
  sensor_noise: 1.751112096197115
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.083328385491363
    onset: 0.5
    duration: 1.44556870946794
    rise: 0.3486298507687667
    off_axis_deg: 19.063209760740765
    tremor: 0.07026923960131316
  label: down
- name: cube-down-32
  object:
    shape: cube
    mass: 0.06147949138648439
  grasp_force: 1.9158995085334825
  sensor_noise: 1.2287537920983527
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.5759221647917405
    onset: 0.5
    duration: 1.9606177645622953
    rise: 0.77638687800362
    off_axis_deg: 12.954215088867134
    tremor: 0.05760440595396735
  label: down
- name: cube-down-33
  object:
    shape: cube
    mass: 0.04402689104428088
  grasp_force: 2.059589190577941
  sensor_noise: 1.1756615516553197
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.8821429815829
    onset: 0.5
    duration: 1.2778705208033803
    rise: 0.40365013552192847
    off_axis_deg: 14.17383564943144
    tremor: 0.016348836984821605
  label: down
- name: cube-down-34
  object:
    shape: cube
    mass: 0.09688613736841714
  grasp_force: 2.0001887354558825
  sensor_noise: 1.1800813869887796
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.1351175693433726
    onset: 0.5
    duration: 1.7541312772358189
    rise: 0.3491010080071236
    off_axis_deg: 1.4414656242305446
    tremor: 0.05265812014029457
  label: down
- name: cube-down-35
  object:
    shape: cube
    mass: 0.04879326321767112
  grasp_force: 1.8350422843933076
  sensor_noise: 1.7807787464499025
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.926683532807195
    onset: 0.5
    duration: 1.0838601244475543
    rise: 0.24336293781794877
    off_axis_deg: 10.190865520414958
    tremor: 0.049880639000089884
  label: down
- name: cube-down-36
  object:
    shape: cube
    mass: 0.04881991219973454
  grasp_force: 2.1812657561274054
  sensor_noise: 0.8315161699717195
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.9611248451725407
    onset: 0.5
    duration: 1.8199196371658415
    rise: 0.4854094914783267
    off_axis_deg: 5.022826395941329
    tremor: 0.020974607882137758
  label: down
- name: cube-down-37
  object:
    shape: cube
    mass: 0.04073060660764102
  grasp_force: 2.239902558905879
  sensor_noise: 0.5503954441353389
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.5880286488262287
    onset: 0.5
    duration: 1.4212118822579713
    rise: 0.3887518685878777
    off_axis_deg: 11.944121997826153
    tremor: 0.029165189849223595
  label: down
- name: cube-down-38
  object:
    shape: cube
    mass: 0.09279706738552299
  grasp_force: 1.7953875297753872
  sensor_noise: 0.5276156467740418
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.095968148100053
    onset: 0.5
    duration: 1.474408091932617
    rise: 0.2598200021987737
    off_axis_deg: 16.678056367488388
    tremor: 0.07637183855189492
  label: down
- name: cube-down-39
  object:
    shape: cube
    mass: 0.06407826549249485
  grasp_force: 2.194217104674818
  sensor_noise: 1.1077546202740118
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.5307771522368392
    onset: 0.5
    duration: 1.8304515828273735
    rise: 0.4223942143681394
    off_axis_deg: 6.722145276305138
    tremor: 0.05173528808904135
  label: down
- name: cube-down-40
  object:
    shape: cube
    mass: 0.07102992873407053
  grasp_force: 2.298102514958949
  sensor_noise: 0.8834509733365614
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.158529028485921
    onset: 0.5
    duration: 1.4646558871131519
    rise: 0.5308991873596043
    off_axis_deg: 16.463476022993145
    tremor: 0.04465357858577769
  label: down
- name: cube-down-41
  object:
    shape: cube
    mass: 0.046211144163163846
  grasp_force: 2.2808340604508914
  sensor_noise: 1.1177773492408511
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.137849132641338
    onset: 0.5
    duration: 1.9604898142134273
    rise: 0.48524370966144026
    off_axis_deg: 4.910770525125692
    tremor: 0.010893239065786214
  label: down
- name: cube-down-42
  object:
    shape: cube
    mass: 0.08468385371804929
  grasp_force: 2.1062225047359844
  sensor_noise: 1.169780814798055
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.776599922558007
    onset: 0.5
    duration: 1.977901824446747
    rise: 0.5885641395737682
    off_axis_deg: 11.364394266650748
    tremor: 0.07269014150831805
  label: down
- name: cube-down-43
  object:
    shape: cube
    mass: 0.09477468830931123
  grasp_force: 2.1626933737658107
  sensor_noise: 0.6778414333548032
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.4290675544270455
    onset: 0.5
    duration: 1.9525597034985291
    rise: 0.5370253524105861
    off_axis_deg: 10.32459798864515
    tremor: 0.049007182062609615
  label: down
- name: cube-down-44
  object:
    shape: cube
    mass: 0.08290983362186892
  grasp_force: 1.7503227762091045
  sensor_noise: 0.5845144155850446
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.4273418537125915
    onset: 0.5
    duration: 1.1970775982434079
    rise: 0.21823869585529299
    off_axis_deg: 0.9677358204308661
    tremor: 0.0477157074638529
  label: down
- name: cube-down-45
  object:
    shape: cube
    mass: 0.07433735105698176
  grasp_force: 1.9731748756462648
  sensor_noise: 0.5134240304633154
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.5054744927449857
    onset: 0.5
    duration: 1.3150836323780009
    rise: 0.511509656694293
    off_axis_deg: 15.92454780768853
    tremor: 0.07285224091623213
  label: down
- name: cube-down-46
  object:
    shape: cube
    mass: 0.044339205844621137
  grasp_force: 2.095398889748614
  sensor_noise: 0.5799303410208678
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.4956465228867866
    onset: 0.5
    duration: 1.7600396673433458
    rise: 0.5493132535775983
    off_axis_deg: 19.806002143760693
    tremor: 0.049092108276106286
  label: down
- name: cube-down-47
  object:
    shape: cube
    mass: 0.049968007800383824
  grasp_force: 2.2596865464542026
  sensor_noise: 0.948516997569905
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.7300487274764715
    onset: 0.5
    duration: 1.888372818951222
    rise: 0.5236556159500663
    off_axis_deg: 1.6800609724507343
    tremor: 0.029409038135645663
  label: down
- name: cube-joint_grasp-0
  object:
    shape: cube
    mass: 0.0665629325969656
  grasp_force: 2.058448296862185
  sensor_noise: 1.8618618737586565
  perturbations:
  - kind: hold
    magnitude: 0.22059925474668637
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0476429349970074
  label: joint_grasp
- name: cube-joint_grasp-1
  object:
    shape: cube
    mass: 0.08032036764887075
  grasp_force: 1.8253744505861589
  sensor_noise: 1.2648237899412846
  perturbations:
  - kind: hold
    magnitude: 0.22788842756298885
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06990000794641117
  label: joint_grasp
- name: cube-joint_grasp-2
  object:
    shape: cube
    mass: 0.07483416339531121
  grasp_force: 2.1115464169984874
  sensor_noise: 1.1445444166221042
  perturbations:
  - kind: hold
    magnitude: 0.1934585546219343
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.02116940212231557
  label: joint_grasp
- name: cube-joint_grasp-3
  object:
    shape: cube
    mass: 0.07609590603455106
  grasp_force: 1.8348888200393794
  sensor_noise: 0.5072394138229457
  perturbations:
  - kind: hold
    magnitude: 0.25001149735853256
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04193054217341577
  label: joint_grasp
- name: cube-joint_grasp-4
  object:
    shape: cube
    mass: 0.08096416346725872
  grasp_force: 1.8786769039767726
  sensor_noise: 1.0514897986643006
  perturbations:
  - kind: hold
    magnitude: 0.3895650847691611
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0739323522252838
  label: joint_grasp
- name: cube-joint_grasp-5
  object:
    shape: cube
    mass: 0.04964387538403809
  grasp_force: 2.052086927315202
  sensor_noise: 1.899251274721683
  perturbations:
  - kind: hold
    magnitude: 0.4637407718631835
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08795060834707052
  label: joint_grasp
- name: cube-joint_grasp-6
  object:
    shape: cube
    mass: 0.0569208141086109
  grasp_force: 2.27575348503598
  sensor_noise: 0.7994742470023664
  perturbations:
  - kind: hold
    magnitude: 0.2607520532344916
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.029130732670039426
  label: joint_grasp
- name: cube-joint_grasp-7
  object:
    shape: cube
    mass: 0.07393668002731918
  grasp_force: 2.133591343680456
  sensor_noise: 1.5314511151333479
  perturbations:
  - kind: hold
    magnitude: 0.10287503157445005
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0985974956473728
  label: joint_grasp
- name: cube-joint_grasp-8
  object:
    shape: cube
    mass: 0.058600588175226044
  grasp_force: 2.144831154971968
  sensor_noise: 1.889903952990621
  perturbations:
  - kind: hold
    magnitude: 0.41206676686536636
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.061859235443283325
  label: joint_grasp
- name: cube-joint_grasp-9
  object:
    shape: cube
    mass: 0.07231952029832531
  grasp_force: 1.78626393116896
  sensor_noise: 1.0731094345994214
  perturbations:
  - kind: hold
    magnitude: 0.42900079030015503
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07449467987368624
  label: joint_grasp
- name: cube-joint_grasp-10
  object:
    shape: cube
    mass: 0.07981140028605159
  grasp_force: 2.108858257659025
  sensor_noise: 1.0243126775387301
  perturbations:
  - kind: hold
    magnitude: 0.4920812161539979
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04690386214835299
  label: joint_grasp
- name: cube-joint_grasp-11
  object:
    shape: cube
    mass: 0.0512278221465005
  grasp_force: 2.1012308846626273
  sensor_noise: 0.7537880179619926
  perturbations:
  - kind: hold
    magnitude: 0.490109251430777
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06604173840781728
  label: joint_grasp
- name: cube-joint_grasp-12
  object:
    shape: cube
    mass: 0.04720850430047427
  grasp_force: 1.7141711073338897
  sensor_noise: 1.4018093146603168
  perturbations:
  - kind: hold
    magnitude: 0.116859805896314
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.024195434224247397
  label: joint_grasp
- name: cube-joint_grasp-13
  object:
    shape: cube
    mass: 0.06474656981135801
  grasp_force: 1.9689734129120922
  sensor_noise: 1.743443917334005
  perturbations:
  - kind: hold
    magnitude: 0.1517580645102207
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08946659205463302
  label: joint_grasp
- name: cube-joint_grasp-14
  object:
    shape: cube
    mass: 0.0643001273524989
  grasp_force: 2.21178816548259
  sensor_noise: 0.7270188931085223
  perturbations:
  - kind: hold
    magnitude: 0.11922786671074492
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05486607900275821
  label: joint_grasp
- name: cube-joint_grasp-15
  object:
    shape: cube
    mass: 0.052939179559806995
  grasp_force: 1.9869516440302932
  sensor_noise: 1.7302947188611246
  perturbations:
  - kind: hold
    magnitude: 0.45417151214283724
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.02694518609873726
  label: joint_grasp
- name: cube-joint_grasp-16
  object:
    shape: cube
    mass: 0.05542539183924335
  grasp_force: 1.8829165211975707
  sensor_noise: 0.7615513530793334
  perturbations:
  - kind: hold
    magnitude: 0.28681137121597927
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0242868890161256
  label: joint_grasp
- name: cube-joint_grasp-17
  object:
    shape: cube
    mass: 0.05183673157695688
  grasp_force: 1.7390770357922611
  sensor_noise: 1.1853987142971865
  perturbations:
  - kind: hold
    magnitude: 0.4759951627356437
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03225065196530387
  label: joint_grasp
- name: cube-joint_grasp-18
  object:
    shape: cube
    mass: 0.09322850886087183
  grasp_force: 1.8894586667822733
  sensor_noise: 1.6206959313608147
  perturbations:
  - kind: hold
    magnitude: 0.43705070682199654
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06840337502169146
  label: joint_grasp
- name: cube-joint_grasp-19
  object:
    shape: cube
    mass: 0.0831553411445957
  grasp_force: 2.0792726574372526
  sensor_noise: 1.895876655773783
  perturbations:
  - kind: hold
    magnitude: 0.41149495830986405
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05362097145520901
  label: joint_grasp
- name: cube-joint_grasp-20
  object:
    shape: cube
    mass: 0.057456971113002075
  grasp_force: 1.794100796395805
  sensor_noise: 1.268200696554675
  perturbations:
  - kind: hold
    magnitude: 0.1916547475696004
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03878857673757605
  label: joint_grasp
- name: cube-joint_grasp-21
  object:
    shape: cube
    mass: 0.09292290484789645
  grasp_force: 2.119847602022238
  sensor_noise: 1.309196939168492
  perturbations:
  - kind: hold
    magnitude: 0.43725306889525817
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.062030440833183945
  label: joint_grasp
- name: cube-joint_grasp-22
  object:
    shape: cube
    mass: 0.06366576105423188
  grasp_force: 2.1113042665475086
  sensor_noise: 1.4131820526621894
  perturbations:
  - kind: hold
    magnitude: 0.18340313918655815
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04548649051673771
  label: joint_grasp
- name: cube-joint_grasp-23
  object:
    shape: cube
    mass: 0.07365927580678966
  grasp_force: 1.831184827670497
  sensor_noise: 1.8753243838403666
  perturbations:
  - kind: hold
    magnitude: 0.11772116824730455
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09010894770423716
  label: joint_grasp
- name: cube-joint_grasp-24
  object:
    shape: cube
    mass: 0.09879483367338147
  grasp_force: 2.069144149936608
  sensor_noise: 0.8178419259170246
  perturbations:
  - kind: hold
    magnitude: 0.4239017870887215
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0553067355444162
  label: joint_grasp
- name: cube-joint_grasp-25
  object:
    shape: cube
    mass: 0.08274691782302182
  grasp_force: 1.8935991433715076
  sensor_noise: 0.8321772048472551
  perturbations:
  - kind: hold
    magnitude: 0.4816952704815435
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.026059772852232977
  label: joint_grasp
- name: cube-joint_grasp-26
  object:
    shape: cube
    mass: 0.04348534085439357
  grasp_force: 2.16966854335059
  sensor_noise: 1.6632552698006917
  perturbations:
  - kind: hold
    magnitude: 0.2245904282484672
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04992473598601686
  label: joint_grasp
- name: cube-joint_grasp-27
  object:
    shape: cube
    mass: 0.08127561089637245
  grasp_force: 2.0598770812544087
  sensor_noise: 1.4727175815709947
  perturbations:
  - kind: hold
    magnitude: 0.2741330013759261
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09841946267384735
  label: joint_grasp
- name: cube-joint_grasp-28
  object:
    shape: cube
    mass: 0.04887927715027968
  grasp_force: 2.0790431073333213
  sensor_noise: 0.8091685685129025
  perturbations:
  - kind: hold
    magnitude: 0.23394352415957012
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04380192302262808
  label: joint_grasp
- name: cube-joint_grasp-29
  object:
    shape: cube
    mass: 0.08950799767884957
  grasp_force: 2.0479643440640567
  sensor_noise: 0.9961896703510721
  perturbations:
  - kind: hold
    magnitude: 0.31423331831163903
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.056899126671238656
  label: joint_grasp
- name: cube-joint_grasp-30
  object:
    shape: cube
    mass: 0.07264826725313817
  grasp_force: 1.8425248441281061
  sensor_noise: 1.0610937629497528
  perturbations:
  - kind: hold
    magnitude: 0.2833671119929452
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.026655562817508693
  label: joint_grasp
- name: cube-joint_grasp-31
  object:
    shape: cube
    mass: 0.04086063715094959
  grasp_force: 2.056181441195306
  sensor_noise: 0.8106049736844221
  perturbations:
  - kind: hold
    magnitude: 0.42087262393179903
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.02200472463342627
  label: joint_grasp
- name: cube-joint_grasp-32
  object:
    shape: cube
    mass: 0.05339221145280292
  grasp_force: 2.0779207220814095
  sensor_noise: 0.6979962687186545
  perturbations:
  - kind: hold
    magnitude: 0.26828351383903326
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04386198910743834
  label: joint_grasp
- name: cube-joint_grasp-33
  object:
    shape: cube
    mass: 0.056111846537516316
  grasp_force: 1.840945926898189
  sensor_noise: 1.9639134590160863
  perturbations:
  - kind: hold
    magnitude: 0.22786612862906913
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.029430025082527136
  label: joint_grasp
- name: cube-joint_grasp-34
  object:
    shape: cube
    mass: 0.09491420777341568
  grasp_force: 1.7950102981467924
  sensor_noise: 1.6050477090822928
  perturbations:
  - kind: hold
    magnitude: 0.36352947245845857
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0774124242173589
  label: joint_grasp
- name: cube-joint_grasp-35
  object:
    shape: cube
    mass: 0.08640128160234624
  grasp_force: 1.8081818085195551
  sensor_noise: 0.555955073743962
  perturbations:
  - kind: hold
    magnitude: 0.27229320662500966
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.055590405353888914
  label: joint_grasp
- name: cube-joint_grasp-36
  object:
    shape: cube
    mass: 0.05419704629266443
  grasp_force: 2.1860080709888634
  sensor_noise: 0.6635333187861872
  perturbations:
  - kind: hold
    magnitude: 0.2990039665731293
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.062277212047521874
  label: joint_grasp
- name: cube-joint_grasp-37
  object:
    shape: cube
    mass: 0.04056165603307247
  grasp_force: 2.186543325991602
  sensor_noise: 1.037269218551742
  perturbations:
  - kind: hold
    magnitude: 0.2832175815991434
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.032866111921045674
  label: joint_grasp
- name: cube-joint_grasp-38
  object:
    shape: cube
    mass: 0.06394638025518518
  grasp_force: 1.9715172167835948
  sensor_noise: 1.4034603678642077
  perturbations:
  - kind: hold
    magnitude: 0.11418961062142481
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.054194973700114266
  label: joint_grasp
- name: cube-joint_grasp-39
  object:
    shape: cube
    mass: 0.06934060244738707
  grasp_force: 2.2715137130349827
  sensor_noise: 1.393573554590518
  perturbations:
  - kind: hold
    magnitude: 0.3742843753823931
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05521498251705971
  label: joint_grasp
- name: cube-joint_grasp-40
  object:
    shape: cube
    mass: 0.06962704044062193
  grasp_force: 2.2895279147517504
  sensor_noise: 1.1226242902271109
  perturbations:
  - kind: hold
    magnitude: 0.49749747477694595
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0687567692878349
  label: joint_grasp
- name: cube-joint_grasp-41
  object:
    shape: cube
    mass: 0.0949820473009961
  grasp_force: 2.046106569038311
  sensor_noise: 1.7325548927687167
  perturbations:
  - kind: hold
    magnitude: 0.4288863217097134
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05085811921409027
  label: joint_grasp
- name: cube-joint_grasp-42
  object:
    shape: cube
    mass: 0.05975417800851207
  grasp_force: 2.2637519076982353
  sensor_noise: 0.993976839017914
  perturbations:
  - kind: hold
    magnitude: 0.41337861356826444
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.034193573443166446
  label: joint_grasp
- name: cube-joint_grasp-43
  object:
    shape: cube
    mass: 0.06934698399793907
  grasp_force: 1.9267199406933606
  sensor_noise: 0.913938440762268
  perturbations:
  - kind: hold
    magnitude: 0.19523131916861153
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09721352384978961
  label: joint_grasp
- name: cube-joint_grasp-44
  object:
    shape: cube
    mass: 0.08013023128854974
  grasp_force: 1.9790110369859168
  sensor_noise: 1.3592678693179525
  perturbations:
  - kind: hold
    magnitude: 0.4382014694339721
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07414641484295842
  label: joint_grasp
- name: cube-joint_grasp-45
  object:
    shape: cube
    mass: 0.04770367193128564
  grasp_force: 1.8265207636306073
  sensor_noise: 1.8369982500467632
  perturbations:
  - kind: hold
    magnitude: 0.3230731519205774
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06723794323868063
  label: joint_grasp
- name: cube-joint_grasp-46
  object:
    shape: cube
    mass: 0.04977952169076487
  grasp_force: 1.7822089260898017
  sensor_noise: 0.8250439182849294
  perturbations:
  - kind: hold
    magnitude: 0.2301788014529833
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06471253693159641
  label: joint_grasp
- name: cube-joint_grasp-47
  object:
    shape: cube
    mass: 0.062346140881709124
  grasp_force: 2.1065144567921634
  sensor_noise: 1.1469462539270914
  perturbations:
  - kind: hold
    magnitude: 0.30573120750429794
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09615100100172261
  label: joint_grasp
- name: cube-twist-0
  object:
    shape: cube
    mass: 0.04253388581813785
  grasp_force: 2.08210363960771
  sensor_noise: 1.60430483673899
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.013685251009027923
    onset: 0.5
    duration: 1.6294681218353892
    rise: 0.5442024062468791
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-1
  object:
    shape: cube
    mass: 0.05156263244863621
  grasp_force: 1.9557934603773663
  sensor_noise: 1.0933072001221324
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.029038562253062727
    onset: 0.5
    duration: 1.053207715446824
    rise: 0.4289320092373794
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-2
  object:
    shape: cube
    mass: 0.08888910325880278
  grasp_force: 2.0158467089365835
  sensor_noise: 1.877737157064365
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.03866428719980166
    onset: 0.5
    duration: 1.358533895123238
    rise: 0.37772652892682806
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-3
  object:
    shape: cube
    mass: 0.07042826645174334
  grasp_force: 1.982167450321512
  sensor_noise: 1.8726285957763258
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.03971603597585912
    onset: 0.5
    duration: 1.0856139278077777
    rise: 0.20308911086249945
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-4
  object:
    shape: cube
    mass: 0.08930507888430879
  grasp_force: 1.9900081521341852
  sensor_noise: 1.7404010931811138
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.033103126648757225
    onset: 0.5
    duration: 1.5680963827582404
    rise: 0.3702722926302936
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-5
  object:
    shape: cube
    mass: 0.07079088990299089
  grasp_force: 1.7445951784102225
  sensor_noise: 1.621307425204237
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.014489827395687247
    onset: 0.5
    duration: 1.1850830948617082
    rise: 0.4593099418253599
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-6
  object:
    shape: cube
    mass: 0.07011450043048392
  grasp_force: 1.7997235363800106
  sensor_noise: 1.874774557403955
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.03531976820086987
    onset: 0.5
    duration: 1.2996908812984778
    rise: 0.500959108025337
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-7
  object:
    shape: cube
    mass: 0.04640082606362468
  grasp_force: 2.1374111694368736
  sensor_noise: 1.6909626742578685
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.015311543204783742
    onset: 0.5
    duration: 1.0939264207913129
    rise: 0.47791205387253616
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-8
  object:
    shape: cube
    mass: 0.0732734116141458
  grasp_force: 1.7899524178216544
  sensor_noise: 0.9420397731186305
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.03798456959718175
    onset: 0.5
    duration: 1.0932072943898314
    rise: 0.30036175164678697
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-9
  object:
    shape: cube
    mass: 0.07365761685471398
  grasp_force: 2.283793259200124
  sensor_noise: 1.5063390759423887
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.03259133089267224
    onset: 0.5
    duration: 1.0704316270082241
    rise: 0.35430575242898543
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-10
  object:
    shape: cube
    mass: 0.04623863449976825
  grasp_force: 1.7232674597764857
  sensor_noise: 1.5017131484658823
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.030201896362244032
    onset: 0.5
    duration: 1.4180501393397604
    rise: 0.46838365951988997
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-11
  object:
    shape: cube
    mass: 0.09650534387883047
  grasp_force: 1.9759027687068376
  sensor_noise: 0.6849878470918689
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.02225107437700344
    onset: 0.5
    duration: 1.2673898989937862
    rise: 0.2999977029656449
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-12
  object:
    shape: cube
    mass: 0.06146417726466363
  grasp_force: 1.961425944659077
  sensor_noise: 0.9403750977639065
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.02016350839192969
    onset: 0.5
    duration: 1.618263852250465
    rise: 0.5380536620123132
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-13
  object:
    shape: cube
    mass: 0.05182508561548539
  grasp_force: 2.284956305157514
  sensor_noise: 1.034229290385602
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.028066317692827338
    onset: 0.5
    duration: 1.113854290685006
    rise: 0.4645622368944329
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-14
  object:
    shape: cube
    mass: 0.07515004554811419
  grasp_force: 1.7279748034335132
  sensor_noise: 1.228370116802016
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.01546401236163955
    onset: 0.5
    duration: 1.2099558255481715
    rise: 0.5807990444296047
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-15
  object:
    shape: cube
    mass: 0.07761951092769967
  grasp_force: 1.8859745494315154
  sensor_noise: 1.3254150343791493
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.03071064029434549
    onset: 0.5
    duration: 0.9776948438224553
    rise: 0.3022023322088226
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-16
  object:
    shape: cube
    mass: 0.07071321552314493
  grasp_force: 2.1629252501719014
  sensor_noise: 1.8383708807948809
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.038594034552554266
    onset: 0.5
    duration: 1.1025478262264974
    rise: 0.41948052692522053
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-17
  object:
    shape: cube
    mass: 0.08981285149895663
  grasp_force: 2.139643706445941
  sensor_noise: 1.9490502932273985
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.023658063749686663
    onset: 0.5
    duration: 1.3226199936088356
    rise: 0.3954189956872277
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-18
  object:
    shape: cube
    mass: 0.061671504023481816
  grasp_force: 1.7349878156649738
  sensor_noise: 1.3528899556656098
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.0309865424397001
    onset: 0.5
    duration: 1.2384195773990023
    rise: 0.4021286732449548
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-19
  object:
    shape: cube
    mass: 0.04972711878052699
  grasp_force: 2.1984559434944253
  sensor_noise: 1.9163118284632064
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.02832471099003985
    onset: 0.5
    duration: 1.1203273006355745
    rise: 0.29391372905908253
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-20
  object:
    shape: cube
    mass: 0.08211300831101657
  grasp_force: 1.7328038195780602
  sensor_noise: 1.879105181098656
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.029231705109365923
    onset: 0.5
    duration: 1.053844683589983
    rise: 0.2554832492018589
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-21
  object:
    shape: cube
    mass: 0.05260172637598399
  grasp_force: 2.208492327693609
  sensor_noise: 1.6294988609665544
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.028613012662635363
    onset: 0.5
    duration: 1.5527029764343214
    rise: 0.4308708926506557
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-22
  object:
    shape: cube
    mass: 0.0604832807053025
  grasp_force: 1.9958003941805527
  sensor_noise: 0.8440675959275672
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.0203682434411646
    onset: 0.5
    duration: 1.2542901089761025
    rise: 0.2683689476634463
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-23
  object:
    shape: cube
    mass: 0.05660120675118348
  grasp_force: 2.0917173086209075
  sensor_noise: 1.6956893550329581
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.024078596190995498
    onset: 0.5
    duration: 1.2862740483267863
    rise: 0.45183299101910446
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-24
  object:
    shape: cube
    mass: 0.044342217351595735
  grasp_force: 2.1597412674628775
  sensor_noise: 1.9331833715108129
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.028082993522866598
    onset: 0.5
    duration: 1.5661725719084338
    rise: 0.4785274936290773
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-25
  object:
    shape: cube
    mass: 0.0809800785328913
  grasp_force: 1.8176450399256863
  sensor_noise: 0.7023766613244065
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.015583850484046403
    onset: 0.5
    duration: 1.2961504874679872
    rise: 0.3347247416543771
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-26
  object:
    shape: cube
    mass: 0.04527193151362309
  grasp_force: 2.105169548899603
  sensor_noise: 1.6780098773382846
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.034609203865383256
    onset: 0.5
    duration: 1.1804894967747344
    rise: 0.5548854199464613
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-27
  object:
    shape: cube
    mass: 0.07285671958569286
  grasp_force: 1.7166192547149797
  sensor_noise: 1.2152739857750885
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.02727625654940504
    onset: 0.5
    duration: 0.8786832853564643
    rise: 0.23242826265009825
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-28
  object:
    shape: cube
    mass: 0.04535087582040655
  grasp_force: 2.2824593067267185
  sensor_noise: 1.712964762159277
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.016414205819026237
    onset: 0.5
    duration: 1.1770592992972304
    rise: 0.5149413669614844
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-29
  object:
    shape: cube
    mass: 0.05932490830132479
  grasp_force: 2.156590938102871
  sensor_noise: 1.6331414199443872
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.02250963433050257
    onset: 0.5
    duration: 1.3922538686578894
    rise: 0.4870396782056099
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-30
  object:
    shape: cube
    mass: 0.08440009609425778
  grasp_force: 2.0525141887274434
  sensor_noise: 0.8319636060241241
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.038832122070322085
    onset: 0.5
    duration: 1.2204120642241303
    rise: 0.5739372119553399
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-31
  object:
    shape: cube
    mass: 0.04718085855444911
  grasp_force: 1.7348088402663606
  sensor_noise: 1.257983745542863
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.02544785760027111
    onset: 0.5
    duration: 1.3588635251984846
    rise: 0.5592616935404218
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-32
  object:
    shape: cube
    mass: 0.09286652766682038
  grasp_force: 1.8448721130778634
  sensor_noise: 1.3242873101506256
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.013965307478484894
    onset: 0.5
    duration: 1.3316755139469538
    rise: 0.5486304223819298
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-33
  object:
    shape: cube
    mass: 0.06446647343409406
  grasp_force: 2.1635170734611657
  sensor_noise: 1.530027082567007
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.021305763812956943
    onset: 0.5
    duration: 1.18683856071856
    rise: 0.41469213696183416
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-34
  object:
    shape: cube
    mass: 0.07494834864753788
  grasp_force: 2.1822907280681045
  sensor_noise: 1.0269215907025973
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.013311420007104491
    onset: 0.5
    duration: 0.8826712055736284
    rise: 0.2039205877352478
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-35
  object:
    shape: cube
    mass: 0.06593231571368105
  grasp_force: 2.165500706077407
  sensor_noise: 1.1065786263544632
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.01503764109730248
    onset: 0.5
    duration: 1.43014804119681
    rise: 0.2584170959551607
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-36
  object:
    shape: cube
    mass: 0.07721105384686368
  grasp_force: 1.8778871255982983
  sensor_noise: 1.766699104216381
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.023591298362784625
    onset: 0.5
    duration: 1.250618316170291
    rise: 0.41868174840512795
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-37
  object:
    shape: cube
    mass: 0.06250532332380179
  grasp_force: 2.218480075626791
  sensor_noise: 1.5681753632909303
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.010992584856051663
    onset: 0.5
    duration: 1.2436735409080946
    rise: 0.5646474959619737
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-38
  object:
    shape: cube
    mass: 0.07148439367659626
  grasp_force: 2.0521960479141086
  sensor_noise: 1.1453266156896875
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.026886150602260545
    onset: 0.5
    duration: 1.3177781942011673
    rise: 0.5605357751149935
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-39
  object:
    shape: cube
    mass: 0.06999049671205868
  grasp_force: 1.8786110913270522
  sensor_noise: 1.445750605748699
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.03124084618936649
    onset: 0.5
    duration: 1.619366211963451
    rise: 0.4349482101429337
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-40
  object:
    shape: cube
    mass: 0.06991849382835157
  grasp_force: 1.7225518996188554
  sensor_noise: 1.2423875276906489
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.03783066921957707
    onset: 0.5
    duration: 1.2130340433425733
    rise: 0.5162974209584079
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-41
  object:
    shape: cube
    mass: 0.09315484827815729
  grasp_force: 1.8035926304563714
  sensor_noise: 1.3853593920217657
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.035349744361068094
    onset: 0.5
    duration: 1.0491700017476253
    rise: 0.20186728257551068
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-42
  object:
    shape: cube
    mass: 0.05300269196945311
  grasp_force: 2.2676979906168686
  sensor_noise: 0.6287378968277827
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.017924831269597687
    onset: 0.5
    duration: 1.2011184476934433
    rise: 0.3864838662960939
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-43
  object:
    shape: cube
    mass: 0.09063670337114665
  grasp_force: 1.818011219178556
  sensor_noise: 1.3352366597356613
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.028579754538451116
    onset: 0.5
    duration: 1.0351983405496137
    rise: 0.28495360670553344
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-44
  object:
    shape: cube
    mass: 0.05892307664600564
  grasp_force: 2.0160742433599053
  sensor_noise: 0.8776925851905071
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.03511969149456907
    onset: 0.5
    duration: 1.3103176027318035
    rise: 0.28983600970318785
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-45
  object:
    shape: cube
    mass: 0.04775358611837049
  grasp_force: 2.012093140618398
  sensor_noise: 0.5992995657769449
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.01938676480890448
    onset: 0.5
    duration: 1.2935732586761952
    rise: 0.26886178889868145
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-46
  object:
    shape: cube
    mass: 0.07709685579490766
  grasp_force: 2.0192193874655775
  sensor_noise: 0.7735454755242971
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.024717580405455374
    onset: 0.5
    duration: 1.2682083653708878
    rise: 0.4746242302501667
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-twist-47
  object:
    shape: cube
    mass: 0.04414049631855981
  grasp_force: 1.7276230030843078
  sensor_noise: 1.8865922676171654
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.03677928549820159
    onset: 0.5
    duration: 1.112057215517063
    rise: 0.3664153633612984
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cube-bump-0
  object:
    shape: cube
    mass: 0.07541736075139702
  grasp_force: 1.8532955081640297
  sensor_noise: 1.8236553816761074
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 6.820283762877223
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-1
  object:
    shape: cube
    mass: 0.09798451002802397
  grasp_force: 2.138039300529879
  sensor_noise: 1.331772045568175
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 5.549576395651606
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-2
  object:
    shape: cube
    mass: 0.07179961092792288
  grasp_force: 1.7023787611321275
  sensor_noise: 0.6960508969555192
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 3.3278690735537375
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-3
  object:
    shape: cube
    mass: 0.054293988214037636
  grasp_force: 1.9526573713537272
  sensor_noise: 1.7872478570736812
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 9.433289300175794
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-4
  object:
    shape: cube
    mass: 0.04123881128765725
  grasp_force: 1.9759389057133523
  sensor_noise: 1.5252366912610862
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 4.1151770300488355
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-5
  object:
    shape: cube
    mass: 0.040434196005606
  grasp_force: 1.8496285085395665
  sensor_noise: 0.9713001524376721
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 4.3101400720155665
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-6
  object:
    shape: cube
    mass: 0.0532288256983379
  grasp_force: 2.097200209229971
  sensor_noise: 0.8325933503033284
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 4.895907691133312
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-7
  object:
    shape: cube
    mass: 0.06732387312791165
  grasp_force: 1.818910038079643
  sensor_noise: 1.2434271834191484
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 9.558782906623108
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-8
  object:
    shape: cube
    mass: 0.08930573625110236
  grasp_force: 2.150816163025504
  sensor_noise: 1.913736323573632
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 6.87126566994172
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-9
  object:
    shape: cube
    mass: 0.08150354646222427
  grasp_force: 1.9116072358148344
  sensor_noise: 1.307489263350922
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 9.444584789497128
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-10
  object:
    shape: cube
    mass: 0.07045719216735141
  grasp_force: 1.9527601481969545
  sensor_noise: 1.487213467613929
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 3.6655260580008564
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-11
  object:
    shape: cube
    mass: 0.06273641541447694
  grasp_force: 1.7815117827123226
  sensor_noise: 1.8719355218698805
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 8.186176059976395
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-12
  object:
    shape: cube
    mass: 0.06635862973486996
  grasp_force: 1.7424661385790159
  sensor_noise: 0.6695419796337063
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 6.6699998479787945
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-13
  object:
    shape: cube
    mass: 0.0463705747080752
  grasp_force: 1.917730109157595
  sensor_noise: 0.7716304152903957
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 3.7284864174637997
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-14
  object:
    shape: cube
    mass: 0.047242936181188744
  grasp_force: 1.7723463848248642
  sensor_noise: 1.7471510197435722
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 3.780123231438781
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-15
  object:
    shape: cube
    mass: 0.08984967135134977
  grasp_force: 2.2766066159621827
  sensor_noise: 1.6013417135052517
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 3.5107367136360472
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-16
  object:
    shape: cube
    mass: 0.048113655129398386
  grasp_force: 1.787314276738295
  sensor_noise: 0.6467274929765136
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 3.39142446563702
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-17
  object:
    shape: cube
    mass: 0.08769506916414938
  grasp_force: 1.946444665355848
  sensor_noise: 0.79291180423654
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 3.6511835660290415
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-18
  object:
    shape: cube
    mass: 0.07414878569708303
  grasp_force: 2.1668493491824616
  sensor_noise: 1.3741362768969851
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 8.62031974283161
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-19
  object:
    shape: cube
    mass: 0.0708675264078659
  grasp_force: 2.051163711775293
  sensor_noise: 1.86159745556408
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 7.727118620379264
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-20
  object:
    shape: cube
    mass: 0.04699954797838055
  grasp_force: 2.116685489641037
  sensor_noise: 0.9355909480497744
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 6.936787480965457
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-21
  object:
    shape: cube
    mass: 0.07244106348343152
  grasp_force: 1.7848123193514382
  sensor_noise: 0.5406831417868576
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 9.823716835974915
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-22
  object:
    shape: cube
    mass: 0.04182147787849492
  grasp_force: 1.7310841678840858
  sensor_noise: 1.1877778980713
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 6.790078916411858
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-23
  object:
    shape: cube
    mass: 0.09953409839281954
  grasp_force: 2.129564561568129
  sensor_noise: 1.7310038834468753
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 8.735167130631167
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-24
  object:
    shape: cube
    mass: 0.09658037636141542
  grasp_force: 2.281355891783832
  sensor_noise: 0.991474181197971
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 6.558832626935107
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-25
  object:
    shape: cube
    mass: 0.09872574189400213
  grasp_force: 2.054779568224851
  sensor_noise: 1.1000452407692398
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 3.2362888879572917
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-26
  object:
    shape: cube
    mass: 0.08373685372344483
  grasp_force: 1.7076003040734087
  sensor_noise: 1.4728062718323893
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 7.729118185941304
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-27
  object:
    shape: cube
    mass: 0.09950919296744408
  grasp_force: 1.9090977546918428
  sensor_noise: 1.3357690650692007
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 6.894318118821646
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-28
  object:
    shape: cube
    mass: 0.049772451300575796
  grasp_force: 2.1427447769016146
  sensor_noise: 1.5545995895686873
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 4.545698998722264
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-29
  object:
    shape: cube
    mass: 0.04406407027250475
  grasp_force: 1.9362357937591126
  sensor_noise: 0.6758543109168658
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 4.937342370828842
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-30
  object:
    shape: cube
    mass: 0.04101817855233273
  grasp_force: 1.9413493531656494
  sensor_noise: 1.0410162183241085
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 5.698918728297032
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-31
  object:
    shape: cube
    mass: 0.0424148005327862
  grasp_force: 1.9609854491567955
  sensor_noise: 1.480571923361397
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 5.269473029648008
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-32
  object:
    shape: cube
    mass: 0.07399965667708672
  grasp_force: 2.1812832270819635
  sensor_noise: 1.2876538971632703
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 8.395240431877376
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-33
  object:
    shape: cube
    mass: 0.07344139855294157
  grasp_force: 1.7502260941202918
  sensor_noise: 1.203059151213684
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 3.2412286509264865
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-34
  object:
    shape: cube
    mass: 0.09733937425124956
  grasp_force: 1.7276931388435728
  sensor_noise: 0.8120634115536479
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 9.028785382989824
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-35
  object:
    shape: cube
    mass: 0.0944602790573514
  grasp_force: 2.135630047313271
  sensor_noise: 1.7801539249010756
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 4.823053304377346
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-36
  object:
    shape: cube
    mass: 0.093722771199886
  grasp_force: 1.7606848021357655
  sensor_noise: 0.964090680553497
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 7.836209850012869
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-37
  object:
    shape: cube
    mass: 0.09600702314784543
  grasp_force: 2.209213502182058
  sensor_noise: 0.816646923760413
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 5.929236755904169
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-38
  object:
    shape: cube
    mass: 0.09933460113336794
  grasp_force: 2.121792958037701
  sensor_noise: 1.6908583436719888
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 9.676259785131649
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-39
  object:
    shape: cube
    mass: 0.0730267131036986
  grasp_force: 1.7921597183789686
  sensor_noise: 1.3605084796120215
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 9.407712504814778
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-40
  object:
    shape: cube
    mass: 0.0726689559906651
  grasp_force: 2.295872766947671
  sensor_noise: 1.8912976210727463
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 9.76958078745388
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-41
  object:
    shape: cube
    mass: 0.08603988630833707
  grasp_force: 1.8528540929800612
  sensor_noise: 0.6477353159017625
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 3.190627282060585
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-42
  object:
    shape: cube
    mass: 0.07128702568031142
  grasp_force: 2.1529765710403503
  sensor_noise: 0.6961428008745946
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 9.816779994562078
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-43
  object:
    shape: cube
    mass: 0.08842029893471307
  grasp_force: 1.8939593451642185
  sensor_noise: 1.913999431733513
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 6.341654862565148
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-44
  object:
    shape: cube
    mass: 0.055236034247252666
  grasp_force: 1.907004997927256
  sensor_noise: 0.9082565268189742
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 5.617034425259976
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-45
  object:
    shape: cube
    mass: 0.07466869881931565
  grasp_force: 2.072219641357735
  sensor_noise: 1.2567655518257643
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 6.168828981992446
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-46
  object:
    shape: cube
    mass: 0.06113659253059067
  grasp_force: 1.8401696240872734
  sensor_noise: 0.641530995379396
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 3.111395427602922
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-bump-47
  object:
    shape: cube
    mass: 0.08400517866749638
  grasp_force: 2.1524179009319915
  sensor_noise: 1.7090665450613916
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 7.4915017177884575
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cube-sequence-front-up
  object:
    shape: cube
    mass: 0.046503685803126006
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.5297662534605387
    onset: 0.5
    duration: 1.8925944983654548
    rise: 0.7714132245016314
    off_axis_deg: 5.780011353803043
    tremor: 0.0008199339685785568
  - kind: pull
    direction: up
    magnitude: 2.995957420412123
    onset: 3.1925944983654544
    duration: 1.5874282857611361
    rise: 0.46269842546485557
    off_axis_deg: 0.7268045023638381
    tremor: 0.012799445225109158
  - kind: pull
    direction: back
    magnitude: 2.6375746605539736
    onset: 5.58002278412659
    duration: 1.307604991487522
    rise: 0.3638905645443953
    off_axis_deg: 7.2832459615555685
    tremor: 0.022984522886985194
  label: sequence
- name: cube-sequence-front-down
  object:
    shape: cube
    mass: 0.06643339018554961
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.431351607806955
    onset: 0.5
    duration: 2.2141424961476623
    rise: 0.7257737856067406
    off_axis_deg: 12.067107985317861
    tremor: 0.04921395584266215
  - kind: pull
    direction: down
    magnitude: 4.220042804912254
    onset: 3.514142496147662
    duration: 1.542140400323274
    rise: 0.41833572126133267
    off_axis_deg: 16.466915167117904
    tremor: 0.037375030425875526
  - kind: pull
    direction: back
    magnitude: 3.6499608280627407
    onset: 5.856282896470936
    duration: 1.7211370127892514
    rise: 0.6434992529684218
    off_axis_deg: 1.8213663066667518
    tremor: 0.01861527324956475
  label: sequence
- name: cube-sequence-front-twist
  object:
    shape: cube
    mass: 0.07032679687295391
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.8597055992010705
    onset: 0.5
    duration: 1.4676912707771463
    rise: 0.4849079006667273
    off_axis_deg: 6.4813334067728
    tremor: 0.0438136710826058
  - kind: torque
    axis: -roll
    magnitude: 0.030457669255708773
    onset: 2.7676912707771466
    duration: 1.4646047486460554
    rise: 0.3627657398802793
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.799917608694104
    onset: 5.032296019423202
    duration: 1.8244600019890331
    rise: 0.5096086860345306
    off_axis_deg: 15.798170521989366
    tremor: 0.010810909862912289
  label: sequence
- name: cube-sequence-front-bump
  object:
    shape: cube
    mass: 0.054605679145906735
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.6744238014723707
    onset: 0.5
    duration: 1.2489029262459252
    rise: 0.2213095203882634
    off_axis_deg: 17.596056331506777
    tremor: 0.010463227351565667
  - kind: impulse
    direction: back
    magnitude: 3.520999863990135
    onset: 2.5489029262459253
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.3689029262459256
    duration: 1.6222434902335179
    rise: 0.4372833131350288
    off_axis_deg: 8.671672780452433
    tremor: 0.0018656540074711804
  label: sequence
- name: cube-sequence-up-front
  object:
    shape: cube
    mass: 0.09331945998863442
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.7142307929470562
    onset: 0.5
    duration: 1.7823017865614532
    rise: 0.2917682320696997
    off_axis_deg: 11.605339802962195
    tremor: 0.06229189766935647
  - kind: pull
    direction: front
    magnitude: 1.7235486797770294
    onset: 3.0823017865614535
    duration: 1.466160944427023
    rise: 0.43119582055512384
    off_axis_deg: 13.916438886064588
    tremor: 0.03302038839434272
  - kind: pull
    direction: back
    magnitude: 3.222001951195365
    onset: 5.3484627309884765
    duration: 1.3642478582729716
    rise: 0.20611067805837957
    off_axis_deg: 13.627785170713441
    tremor: 0.0022335641008695804
  label: sequence
- name: cube-sequence-up-down
  object:
    shape: cube
    mass: 0.06914682911915129
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.443907310070065
    onset: 0.5
    duration: 1.4793711472317237
    rise: 0.47706545723324023
    off_axis_deg: 16.995557839077577
    tremor: 0.021201775979330987
  - kind: pull
    direction: down
    magnitude: 4.562198479670708
    onset: 2.779371147231724
    duration: 1.508894262968951
    rise: 0.3800364050653522
    off_axis_deg: 0.9637766557476968
    tremor: 0.009738239139622422
  - kind: pull
    direction: back
    magnitude: 2.302601875108917
    onset: 5.088265410200675
    duration: 1.6654215256377287
    rise: 0.6522678125042594
    off_axis_deg: 5.905020681056056
    tremor: 0.07781767040440253
  label: sequence
- name: cube-sequence-up-twist
  object:
    shape: cube
    mass: 0.0431495642852807
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.178085825641428
    onset: 0.5
    duration: 2.088941031531361
    rise: 0.7375276109508113
    off_axis_deg: 15.540858127421664
    tremor: 0.024476854239539242
  - kind: torque
    axis: -pitch
    magnitude: 0.01522919512320546
    onset: 3.3889410315313606
    duration: 1.1480239799098553
    rise: 0.3964524828636553
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.9260824819110223
    onset: 5.336965011441216
    duration: 2.008359875403245
    rise: 0.5176108023008246
    off_axis_deg: 12.38921815945671
    tremor: 0.04972687936135257
  label: sequence
- name: cube-sequence-up-bump
  object:
    shape: cube
    mass: 0.05641674227332878
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.208753237211503
    onset: 0.5
    duration: 1.354018517085999
    rise: 0.24054381924373822
    off_axis_deg: 18.58411032320862
    tremor: 0.004157817329393758
  - kind: impulse
    direction: left
    magnitude: 8.06240304827648
    onset: 2.654018517085999
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.474018517085999
    duration: 2.0149380241180697
    rise: 0.5728082499098833
    off_axis_deg: 7.617558227932946
    tremor: 0.06688877579928222
  label: sequence
- name: cube-sequence-down-front
  object:
    shape: cube
    mass: 0.09378435807955773
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.109874573320676
    onset: 0.5
    duration: 1.9445863029840424
    rise: 0.5400449510712276
    off_axis_deg: 7.1573612251080965
    tremor: 0.016899675523062648
  - kind: pull
    direction: front
    magnitude: 3.5614804561229993
    onset: 3.2445863029840423
    duration: 1.4255999491517226
    rise: 0.5926259063145747
    off_axis_deg: 12.03696960906167
    tremor: 0.07538530816440903
  - kind: pull
    direction: back
    magnitude: 3.509020742621637
    onset: 5.470186252135765
    duration: 1.7895381104251706
    rise: 0.34788111492242224
    off_axis_deg: 7.700569313738164
    tremor: 0.06551102881413787
  label: sequence
- name: cube-sequence-down-up
  object:
    shape: cube
    mass: 0.0931668844494056
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.1724612071619323
    onset: 0.5
    duration: 1.1996037473077554
    rise: 0.22905802139091364
    off_axis_deg: 18.17348342043153
    tremor: 0.048039043734356586
  - kind: pull
    direction: up
    magnitude: 2.5263622482184793
    onset: 2.4996037473077557
    duration: 1.2644741057456188
    rise: 0.27408991555484974
    off_axis_deg: 19.891739399962873
    tremor: 0.07041705530637582
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.564077853053375
    duration: 1.777556270373839
    rise: 0.710520349034657
    off_axis_deg: 8.82264574248843
    tremor: 0.025820457174892432
  label: sequence
- name: cube-sequence-down-twist
  object:
    shape: cube
    mass: 0.058236196042528804
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.058461171816263
    onset: 0.5
    duration: 1.680904638608147
    rise: 0.4731724723419192
    off_axis_deg: 8.052305773368804
    tremor: 0.007089224071684921
  - kind: torque
    axis: roll
    magnitude: 0.012183796737707711
    onset: 2.9809046386081466
    duration: 1.2789427731163845
    rise: 0.39227165688591586
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.2734214541124533
    onset: 5.0598474117245305
    duration: 1.655348622573388
    rise: 0.2270048761409442
    off_axis_deg: 6.878144266955955
    tremor: 0.026594351317524554
  label: sequence
- name: cube-sequence-down-bump
  object:
    shape: cube
    mass: 0.06137812827275683
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.9959835654763176
    onset: 0.5
    duration: 1.6088753352348975
    rise: 0.5419327393243034
    off_axis_deg: 17.042544539742675
    tremor: 0.037459962283679385
  - kind: impulse
    direction: right
    magnitude: 8.862615743139205
    onset: 2.9088753352348977
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.405607066508729
    onset: 3.728875335234898
    duration: 1.3655359017513828
    rise: 0.4421600655579129
    off_axis_deg: 1.35190423767374
    tremor: 0.04573681966462921
  label: sequence
- name: cube-sequence-twist-front
  object:
    shape: cube
    mass: 0.04985558701887604
  sensor_noise: 1.0
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.031534358162536115
    onset: 0.5
    duration: 1.388532782371369
    rise: 0.4106619996010172
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 2.4810849505873653
    onset: 2.688532782371369
    duration: 1.4817276165760682
    rise: 0.21149135603300284
    off_axis_deg: 7.918483930360479
    tremor: 0.03515673063454928
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.970260398947437
    duration: 1.5930915350324784
    rise: 0.6734731093262416
    off_axis_deg: 15.35000013617518
    tremor: 0.07360443953606642
  label: sequence
- name: cube-sequence-twist-up
  object:
    shape: cube
    mass: 0.07859229211238652
  sensor_noise: 1.0
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.03450520145025729
    onset: 0.5
    duration: 1.163546940606717
    rise: 0.22330685631156558
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 1.187230628668528
    onset: 2.463546940606717
    duration: 1.5317028719873376
    rise: 0.34641875714254367
    off_axis_deg: 3.062099004493819
    tremor: 0.07202222436177831
  - kind: pull
    direction: back
    magnitude: 3.9423799374783113
    onset: 4.795249812594054
    duration: 2.2316418293339595
    rise: 0.7431831398697628
    off_axis_deg: 6.109238323353409
    tremor: 0.009473940741209299
  label: sequence
- name: cube-sequence-twist-down
  object:
    shape: cube
    mass: 0.0641828472406703
  sensor_noise: 1.0
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.012197547456258657
    onset: 0.5
    duration: 1.283638165102059
    rise: 0.4781871721414337
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 4.747724619641803
    onset: 2.583638165102059
    duration: 1.4545147502593214
    rise: 0.5945799060183325
    off_axis_deg: 9.035834481755447
    tremor: 0.07569359655573696
  - kind: pull
    direction: back
    magnitude: 2.821761175050019
    onset: 4.83815291536138
    duration: 1.5557324643728874
    rise: 0.23226674754244492
    off_axis_deg: 9.595157127777359
    tremor: 0.0682050196932403
  label: sequence
- name: cube-sequence-twist-bump
  object:
    shape: cube
    mass: 0.05656670006991532
  sensor_noise: 1.0
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.010763292787170172
    onset: 0.5
    duration: 1.217807810107725
    rise: 0.32242082712022857
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: impulse
    direction: up
    magnitude: 9.394987816654705
    onset: 2.5178078101077253
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.3378078101077255
    duration: 1.0414767146227022
    rise: 0.20046094096497924
    off_axis_deg: 17.18218768764231
    tremor: 0.029142788093252995
  label: sequence
- name: cube-sequence-bump-front
  object:
    shape: cube
    mass: 0.051366632428411746
  sensor_noise: 1.0
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 8.199602394141442
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 2.531968135679487
    onset: 1.32
    duration: 1.6911326396624518
    rise: 0.40279376842346504
    off_axis_deg: 17.854059045143053
    tremor: 0.0142051252559203
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.8111326396624516
    duration: 1.783125963047002
    rise: 0.3220969277960346
    off_axis_deg: 11.190884339934206
    tremor: 0.06565333291787913
  label: sequence
- name: cube-sequence-bump-up
  object:
    shape: cube
    mass: 0.04555959954074173
  sensor_noise: 1.0
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 5.088454025825063
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 1.866206957731773
    onset: 1.32
    duration: 1.731041178875948
    rise: 0.5720564781684002
    off_axis_deg: 15.068009267656707
    tremor: 0.014122546558259624
  - kind: pull
    direction: back
    magnitude: 4.395789067627866
    onset: 3.851041178875948
    duration: 2.0708722698993487
    rise: 0.7784840511119937
    off_axis_deg: 15.074791536621362
    tremor: 0.022732314785655686
  label: sequence
- name: cube-sequence-bump-down
  object:
    shape: cube
    mass: 0.043415488717644175
  sensor_noise: 1.0
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 5.277606204735436
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 2.3378032475596684
    onset: 1.32
    duration: 1.616669496882686
    rise: 0.27953367887549085
    off_axis_deg: 3.426902163844221
    tremor: 0.0059313912628494595
  - kind: pull
    direction: back
    magnitude: 4.730116026508425
    onset: 3.736669496882686
    duration: 1.771882387884914
    rise: 0.6846410359022306
    off_axis_deg: 4.304565813341606
    tremor: 0.07080802484994575
  label: sequence
- name: cube-sequence-bump-twist
  object:
    shape: cube
    mass: 0.08593340771302117
  sensor_noise: 1.0
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 8.636875981867199
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: torque
    axis: pitch
    magnitude: 0.03285776659743462
    onset: 1.32
    duration: 1.381034240506294
    rise: 0.4925424404062577
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.21650961495339
    onset: 3.5010342405062937
    duration: 2.0281187951240787
    rise: 0.6223099383261648
    off_axis_deg: 15.758740829004338
    tremor: 0.07537040166611533
  label: sequence
- name: cylinder-back-0
  object:
    shape: cylinder
    mass: 0.08370086494925089
  grasp_force: 1.813691053539683
  sensor_noise: 1.3539019342462555
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.668310121805922
    onset: 0.5
    duration: 1.6040946053547565
    rise: 0.24546427699079387
    off_axis_deg: 10.694768961029288
    tremor: 0.06662809979303161
  label: back
- name: cylinder-back-1
  object:
    shape: cylinder
    mass: 0.0921297685921666
  grasp_force: 1.9145847216106038
  sensor_noise: 1.5094857271677866
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.1978761885330007
    onset: 0.5
    duration: 1.6204421804650329
    rise: 0.27901221115692676
    off_axis_deg: 4.358889806592384
    tremor: 0.03241348056278508
  label: back
- name: cylinder-back-2
  object:
    shape: cylinder
    mass: 0.06937146707692586
  grasp_force: 2.266717868405764
  sensor_noise: 1.666991764006351
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.235064395764257
    onset: 0.5
    duration: 1.5036515277506224
    rise: 0.5292733881841496
    off_axis_deg: 1.717858458781798
    tremor: 0.020397772455933917
  label: back
- name: cylinder-back-3
  object:
    shape: cylinder
    mass: 0.07574326286567132
  grasp_force: 1.9017081579503705
  sensor_noise: 1.9825699818073228
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.2731708248163573
    onset: 0.5
    duration: 1.850708245533981
    rise: 0.5313648357981446
    off_axis_deg: 10.300544777932586
    tremor: 0.013901034488204083
  label: back
- name: cylinder-back-4
  object:
    shape: cylinder
    mass: 0.05208411349774536
  grasp_force: 1.9722375083210646
  sensor_noise: 0.8793955305536125
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.4711794873003474
    onset: 0.5
    duration: 1.6858148639348183
    rise: 0.32427140842112867
    off_axis_deg: 17.298615022688946
    tremor: 0.02106891149879128
  label: back
- name: cylinder-back-5
  object:
    shape: cylinder
    mass: 0.051858675397564044
  grasp_force: 1.7215788498332314
  sensor_noise: 0.5139096240981256
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.774497669702272
    onset: 0.5
    duration: 1.5725873791699727
    rise: 0.42004754496181484
    off_axis_deg: 2.6283961039734427
    tremor: 0.050140718299715836
  label: back
- name: cylinder-back-6
  object:
    shape: cylinder
    mass: 0.07343880998471682
  grasp_force: 2.2483480971400507
  sensor_noise: 1.716040147286878
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.1879520749461956
    onset: 0.5
    duration: 1.329876149622545
    rise: 0.27296873631127994
    off_axis_deg: 0.8225689499571809
    tremor: 0.0440099267534199
  label: back
- name: cylinder-back-7
  object:
    shape: cylinder
    mass: 0.09854084260979476
  grasp_force: 1.7871401080493465
  sensor_noise: 0.5074597929311204
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.7189633261437063
    onset: 0.5
    duration: 1.30397903022737
    rise: 0.31901422349393616
    off_axis_deg: 13.865873471866575
    tremor: 0.02138098951338807
  label: back
- name: cylinder-back-8
  object:
    shape: cylinder
    mass: 0.0917618297146134
  grasp_force: 1.776959560761995
  sensor_noise: 0.7331019255797371
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.2931658000812343
    onset: 0.5
    duration: 2.1101262570874617
    rise: 0.7816263802570438
    off_axis_deg: 1.675355228508999
    tremor: 0.012699210448206886
  label: back
- name: cylinder-back-9
  object:
    shape: cylinder
    mass: 0.0774825662149235
  grasp_force: 2.1949018531939726
  sensor_noise: 1.42525390366091
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.945060253199111
    onset: 0.5
    duration: 1.702565623657958
    rise: 0.7977878554218667
    off_axis_deg: 9.327282088721757
    tremor: 0.03755004316706757
  label: back
- name: cylinder-back-10
  object:
    shape: cylinder
    mass: 0.05119851633182844
  grasp_force: 2.0952344031707395
  sensor_noise: 1.8048844346497284
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.155648224786563
    onset: 0.5
    duration: 1.6262155520108
    rise: 0.6435888158392065
    off_axis_deg: 11.317953996899542
    tremor: 0.014175361665030807
  label: back
- name: cylinder-back-11
  object:
    shape: cylinder
    mass: 0.0857945001159258
  grasp_force: 2.2582134092281727
  sensor_noise: 1.2470113977264754
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.9545377649406093
    onset: 0.5
    duration: 1.9363797796053723
    rise: 0.5108008289707558
    off_axis_deg: 1.8406743531491654
    tremor: 0.0602842393506959
  label: back
- name: cylinder-back-12
  object:
    shape: cylinder
    mass: 0.0937286003494825
  grasp_force: 1.8250743987211377
  sensor_noise: 0.9426236467202136
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.3801789601154137
    onset: 0.5
    duration: 1.6029068390353327
    rise: 0.48235565327385904
    off_axis_deg: 11.465102917251468
    tremor: 0.031054919954377713
  label: back
- name: cylinder-back-13
  object:
    shape: cylinder
    mass: 0.06530528967631355
  grasp_force: 1.88639026949935
  sensor_noise: 1.4807927969865775
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.942964675005644
    onset: 0.5
    duration: 1.8302994376033737
    rise: 0.7627039041175361
    off_axis_deg: 0.8956750915088962
    tremor: 0.05075632354969093
  label: back
- name: cylinder-back-14
  object:
    shape: cylinder
    mass: 0.09721093303284956
  grasp_force: 2.2717065652454136
  sensor_noise: 1.5299580679477653
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.3328803834572653
    onset: 0.5
    duration: 1.5480784509869263
    rise: 0.4247428295064777
    off_axis_deg: 13.100286279918766
    tremor: 0.057809960741787646
  label: back
- name: cylinder-back-15
  object:
    shape: cylinder
    mass: 0.07970104872325598
  grasp_force: 2.1720285583765953
  sensor_noise: 0.6690161009481371
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.806651799444046
    onset: 0.5
    duration: 1.661428181848586
    rise: 0.5106260886500487
    off_axis_deg: 9.319189636600315
    tremor: 0.04837428161017624
  label: back
- name: cylinder-back-16
  object:
    shape: cylinder
    mass: 0.04639643412038586
  grasp_force: 1.7063884728530054
  sensor_noise: 1.1550280880332489
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.6967213199447615
    onset: 0.5
    duration: 1.7134526763352458
    rise: 0.5531426798714962
    off_axis_deg: 8.017767165840546
    tremor: 0.06502037388204976
  label: back
- name: cylinder-back-17
  object:
    shape: cylinder
    mass: 0.0886096232364332
  grasp_force: 1.790636227354451
  sensor_noise: 1.4356907245719197
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.2240855180596246
    onset: 0.5
    duration: 1.3755914021413314
    rise: 0.5139396121865787
    off_axis_deg: 16.281990415485105
    tremor: 0.05727341041040486
  label: back
- name: cylinder-back-18
  object:
    shape: cylinder
    mass: 0.049469203401605655
  grasp_force: 2.052080676185227
  sensor_noise: 1.840378525792827
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.405016497649796
    onset: 0.5
    duration: 1.7878093133679718
    rise: 0.5139222063798199
    off_axis_deg: 10.58960687950485
    tremor: 0.07034446711918287
  label: back
- name: cylinder-back-19
  object:
    shape: cylinder
    mass: 0.05531794289409796
  grasp_force: 1.8354044673930863
  sensor_noise: 0.6513028827779854
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.306474641983261
    onset: 0.5
    duration: 1.6165111867937636
    rise: 0.4666437680519564
    off_axis_deg: 3.4930435428485396
    tremor: 0.038449161520770145
  label: back
- name: cylinder-back-20
  object:
    shape: cylinder
    mass: 0.06976615272126302
  grasp_force: 1.883399491244649
  sensor_noise: 1.7064614310754547
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.378435049651661
    onset: 0.5
    duration: 1.9697622120265066
    rise: 0.5031937990216213
    off_axis_deg: 17.539098194709965
    tremor: 0.05159784854579878
  label: back
- name: cylinder-back-21
  object:
    shape: cylinder
    mass: 0.04031821615208676
  grasp_force: 2.0865753945293766
  sensor_noise: 0.9573846310411136
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.4210352391916916
    onset: 0.5
    duration: 1.2714930470174435
    rise: 0.3482085969367881
    off_axis_deg: 14.718841501510962
    tremor: 0.06210804944557981
  label: back
- name: cylinder-back-22
  object:
    shape: cylinder
    mass: 0.04826997096752522
  grasp_force: 1.7911798121744977
  sensor_noise: 1.8879276168707029
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.192474809797302
    onset: 0.5
    duration: 1.5411678640112758
    rise: 0.21832725261940422
    off_axis_deg: 14.06575784322367
    tremor: 0.0027041911810496357
  label: back
- name: cylinder-back-23
  object:
    shape: cylinder
    mass: 0.09650970302034405
  grasp_force: 1.823281040169812
  sensor_noise: 1.8092116948161445
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.30258370939893
    onset: 0.5
    duration: 1.422827697137163
    rise: 0.5004437787265865
    off_axis_deg: 0.22953426459423776
    tremor: 0.01874325221578692
  label: back
- name: cylinder-back-24
  object:
    shape: cylinder
    mass: 0.04697558938247479
  grasp_force: 1.7039937920307562
  sensor_noise: 1.4972020969754236
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.0576610115873897
    onset: 0.5
    duration: 2.160594574878989
    rise: 0.7863018667096346
    off_axis_deg: 19.407752345550513
    tremor: 0.0064597308343846025
  label: back
- name: cylinder-back-25
  object:
    shape: cylinder
    mass: 0.06552591523075753
  grasp_force: 1.9530730463289552
  sensor_noise: 0.8731531457382015
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.215011128657546
    onset: 0.5
    duration: 1.5480857411640194
    rise: 0.630538609403422
    off_axis_deg: 18.91565397239685
    tremor: 0.009542685213020263
  label: back
- name: cylinder-back-26
  object:
    shape: cylinder
    mass: 0.042980983015707436
  grasp_force: 2.153500647474108
  sensor_noise: 1.1410547379120115
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.117312110966151
    onset: 0.5
    duration: 1.4475719324871172
    rise: 0.5915593638385307
    off_axis_deg: 5.689834045903366
    tremor: 0.026217246182183268
  label: back
- name: cylinder-back-27
  object:
    shape: cylinder
    mass: 0.07166875053195904
  grasp_force: 1.8908819410823228
  sensor_noise: 0.8473692743210908
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.5307910905355917
    onset: 0.5
    duration: 1.9224764202171272
    rise: 0.770706967246213
    off_axis_deg: 4.4733592981894805
    tremor: 0.0649486934746949
  label: back
- name: cylinder-back-28
  object:
    shape: cylinder
    mass: 0.07714704370532383
  grasp_force: 2.0722974687474633
  sensor_noise: 1.1531610130082495
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.9687406868523585
    onset: 0.5
    duration: 1.572353664285644
    rise: 0.47497424867567384
    off_axis_deg: 13.149344159092365
    tremor: 0.007053710273439861
  label: back
- name: cylinder-back-29
  object:
    shape: cylinder
    mass: 0.07147500495351275
  grasp_force: 2.1534929343080105
  sensor_noise: 1.203273961238129
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.6570426869369372
    onset: 0.5
    duration: 1.5133130174584788
    rise: 0.6363901173382117
    off_axis_deg: 9.542634993997359
    tremor: 0.002496113256043504
  label: back
- name: cylinder-back-30
  object:
    shape: cylinder
    mass: 0.045456574687681474
  grasp_force: 2.1039361876929528
  sensor_noise: 0.8298023437386104
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.873598903299164
    onset: 0.5
    duration: 1.5191326693487222
    rise: 0.23038393951475275
    off_axis_deg: 5.60380834329675
    tremor: 0.015248044419645277
  label: back
- name: cylinder-back-31
  object:
    shape: cylinder
    mass: 0.05384785882871224
  grasp_force: 1.7138533604420092
  sensor_noise: 0.5626092087299627
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.8615919408349444
    onset: 0.5
    duration: 1.5770450354923127
    rise: 0.47745907684124217
    off_axis_deg: 18.265148930508804
    tremor: 0.06433906661380988
  label: back
- name: cylinder-back-32
  object:
    shape: cylinder
    mass: 0.08960364102995058
  grasp_force: 2.2574141698712604
  sensor_noise: 1.5004654339639558
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.293343299291084
    onset: 0.5
    duration: 1.7678171869803743
    rise: 0.4626227243488499
    off_axis_deg: 2.2235808861307205
    tremor: 0.024270931830216603
  label: back
- name: cylinder-back-33
  object:
    shape: cylinder
    mass: 0.05683651714664721
  grasp_force: 2.2627121507736945
  sensor_noise: 1.7999292638305957
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.4990201205127476
    onset: 0.5
    duration: 1.4868998693402347
    rise: 0.3527559214000794
    off_axis_deg: 0.9543566050092656
    tremor: 0.0015384411033563606
  label: back
- name: cylinder-back-34
  object:
    shape: cylinder
    mass: 0.07414593365603328
  grasp_force: 2.0001422876467
  sensor_noise: 1.4441954881832368
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.5533221776854993
    onset: 0.5
    duration: 2.154235930002325
    rise: 0.7270493973405281
    off_axis_deg: 4.192144659335321
    tremor: 0.0738143187355168
  label: back
- name: cylinder-back-35
  object:
    shape: cylinder
    mass: 0.04951606055578213
  grasp_force: 1.9396898854863263
  sensor_noise: 1.604661866965162
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.468689060639555
    onset: 0.5
    duration: 1.308235878552551
    rise: 0.32012237558838286
    off_axis_deg: 6.72866450901177
    tremor: 0.07087388639654
  label: back
- name: cylinder-back-36
  object:
    shape: cylinder
    mass: 0.05504443951552186
  grasp_force: 2.1091235830549033
  sensor_noise: 1.7522919040795708
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.0950513368855
    onset: 0.5
    duration: 1.6399190169936044
    rise: 0.2080103574719529
    off_axis_deg: 11.634175550671571
    tremor: 0.013545015423009952
  label: back
- name: cylinder-back-37
  object:
    shape: cylinder
    mass: 0.06959023210055823
  grasp_force: 1.9401258641561963
  sensor_noise: 1.7531329898776966
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.2967117621479236
    onset: 0.5
    duration: 2.1637111869670242
    rise: 0.675565899429124
    off_axis_deg: 0.9557697356376771
    tremor: 0.07277214029361101
  label: back
- name: cylinder-back-38
  object:
    shape: cylinder
    mass: 0.04583602196946202
  grasp_force: 2.0325649511626933
  sensor_noise: 1.12835319712016
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.922024644768451
    onset: 0.5
    duration: 1.691040905030524
    rise: 0.6940525575910816
    off_axis_deg: 14.256299050722998
    tremor: 0.03056135195355279
  label: back
- name: cylinder-back-39
  object:
    shape: cylinder
    mass: 0.06551062764198176
  grasp_force: 2.1897499148484645
  sensor_noise: 1.0343077361040667
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.234972253028989
    onset: 0.5
    duration: 1.8967262747210394
    rise: 0.5180292936441369
    off_axis_deg: 13.672762955491038
    tremor: 0.05678618564590107
  label: back
- name: cylinder-back-40
  object:
    shape: cylinder
    mass: 0.04571117085967226
  grasp_force: 2.0271382294931453
  sensor_noise: 1.3969544384722137
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.553354709991812
    onset: 0.5
    duration: 1.557637474642036
    rise: 0.2846626490036298
    off_axis_deg: 2.062943876123844
    tremor: 0.009738413390788266
  label: back
- name: cylinder-back-41
  object:
    shape: cylinder
    mass: 0.046213950828158844
  grasp_force: 1.7868918751515537
  sensor_noise: 1.38461623067978
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.635119291339995
    onset: 0.5
    duration: 1.2605906339820563
    rise: 0.2585277208738971
    off_axis_deg: 13.071165963450227
    tremor: 0.05698673253561805
  label: back
- name: cylinder-back-42
  object:
    shape: cylinder
    mass: 0.07830160659908784
  grasp_force: 2.0572453022402475
  sensor_noise: 1.3343000916965477
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.005107048668151
    onset: 0.5
    duration: 1.6104246827992195
    rise: 0.6605577372529994
    off_axis_deg: 2.188215142406791
    tremor: 0.04800385760242066
  label: back
- name: cylinder-back-43
  object:
    shape: cylinder
    mass: 0.0883011891469906
  grasp_force: 2.130592146897542
  sensor_noise: 1.5616967298392876
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.322613597721403
    onset: 0.5
    duration: 2.06183305985344
    rise: 0.6663112681544769
    off_axis_deg: 0.6253922518920207
    tremor: 0.04476497958033728
  label: back
- name: cylinder-back-44
  object:
    shape: cylinder
    mass: 0.06492862445192407
  grasp_force: 1.7790600271591337
  sensor_noise: 1.3596848634015894
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.202304961666461
    onset: 0.5
    duration: 1.5665973174965708
    rise: 0.2689930198913897
    off_axis_deg: 17.830690250526416
    tremor: 0.03524370992238202
  label: back
- name: cylinder-back-45
  object:
    shape: cylinder
    mass: 0.08838772680723792
  grasp_force: 2.2723557764575704
  sensor_noise: 1.5958596901315294
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.773613771626274
    onset: 0.5
    duration: 1.4260928174266405
    rise: 0.45300823042996946
    off_axis_deg: 4.771176141018865
    tremor: 0.05359090585179379
  label: back
- name: cylinder-back-46
  object:
    shape: cylinder
    mass: 0.08951418351448245
  grasp_force: 1.856572756810399
  sensor_noise: 0.9705173198073545
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.379493499611915
    onset: 0.5
    duration: 1.2474818498083835
    rise: 0.21667123273681366
    off_axis_deg: 1.8951455046619325
    tremor: 0.0017822786666806857
  label: back
- name: cylinder-back-47
  object:
    shape: cylinder
    mass: 0.0862342213076424
  grasp_force: 2.230015365736036
  sensor_noise: 0.7047992508414704
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.0635127584870898
    onset: 0.5
    duration: 1.5001854370147747
    rise: 0.4057847981355763
    off_axis_deg: 2.388952401234805
    tremor: 0.04544692174068249
  label: back
- name: cylinder-front-0
  object:
    shape: cylinder
    mass: 0.08064313278183655
  grasp_force: 2.1296951961339836
  sensor_noise: 0.6564601644290096
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.353329302250552
    onset: 0.5
    duration: 1.669353185005816
    rise: 0.6795183188312204
    off_axis_deg: 19.470951059402935
    tremor: 0.02700119400452186
  label: front
- name: cylinder-front-1
  object:
    shape: cylinder
    mass: 0.05545316450034709
  grasp_force: 1.794996136004143
  sensor_noise: 1.9433551588208822
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.133447042941226
    onset: 0.5
    duration: 1.8008155162182007
    rise: 0.7907041362139908
    off_axis_deg: 3.726337915867328
    tremor: 0.06528765022460713
  label: front
- name: cylinder-front-2
  object:
    shape: cylinder
    mass: 0.08917519899329482
  grasp_force: 2.115024123484187
  sensor_noise: 0.5211929578685282
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.2852183565028685
    onset: 0.5
    duration: 1.0815089037901495
    rise: 0.2538621649560115
    off_axis_deg: 16.358500395830152
    tremor: 0.07822112314518755
  label: front
- name: cylinder-front-3
  object:
    shape: cylinder
    mass: 0.09865472171323994
  grasp_force: 2.197787688277709
  sensor_noise: 0.5579413581761052
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.915598117659271
    onset: 0.5
    duration: 1.4475655997281152
    rise: 0.26806497501877974
    off_axis_deg: 2.243669197838618
    tremor: 0.0003838957015606592
  label: front
- name: cylinder-front-4
  object:
    shape: cylinder
    mass: 0.046916020339783725
  grasp_force: 2.227158445508848
  sensor_noise: 0.9490083288537405
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.749465346937584
    onset: 0.5
    duration: 1.6959872900455308
    rise: 0.6475574702517389
    off_axis_deg: 18.62712882774837
    tremor: 0.07057800501513563
  label: front
- name: cylinder-front-5
  object:
    shape: cylinder
    mass: 0.047297066902820414
  grasp_force: 1.776699156900363
  sensor_noise: 1.8518433115663497
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.297690067526199
    onset: 0.5
    duration: 1.9695761177804103
    rise: 0.7027773000308755
    off_axis_deg: 19.16076019449975
    tremor: 0.033743102660615344
  label: front
- name: cylinder-front-6
  object:
    shape: cylinder
    mass: 0.08912325353415736
  grasp_force: 2.1646250516287533
  sensor_noise: 1.1543738277273794
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.4595883306717399
    onset: 0.5
    duration: 1.8421819442746425
    rise: 0.3751518500185961
    off_axis_deg: 16.38373738033272
    tremor: 0.05944815859688813
  label: front
- name: cylinder-front-7
  object:
    shape: cylinder
    mass: 0.05508853981968753
  grasp_force: 2.1920656378837595
  sensor_noise: 0.7943500838884844
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.648530894731508
    onset: 0.5
    duration: 1.6980703260593202
    rise: 0.5811755131270802
    off_axis_deg: 12.221380637441824
    tremor: 0.05753230238635932
  label: front
- name: cylinder-front-8
  object:
    shape: cylinder
    mass: 0.09504592218011626
  grasp_force: 2.274700336081221
  sensor_noise: 1.6408186452898779
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.548197865935865
    onset: 0.5
    duration: 1.5354299782009475
    rise: 0.22698041300106592
    off_axis_deg: 17.365103723581758
    tremor: 0.0017900330485685957
  label: front
- name: cylinder-front-9
  object:
    shape: cylinder
    mass: 0.06396956713105356
  grasp_force: 2.2611719183198664
  sensor_noise: 1.8914258630931442
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.6125296175100945
    onset: 0.5
    duration: 1.7558991137626316
    rise: 0.7304870442279823
    off_axis_deg: 18.559386390321094
    tremor: 0.07358862398629283
  label: front
- name: cylinder-front-10
  object:
    shape: cylinder
    mass: 0.09782204115447588
  grasp_force: 2.1199642887624335
  sensor_noise: 1.5651616837093156
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.841258685117555
    onset: 0.5
    duration: 1.3355748774591938
    rise: 0.35134261833415104
    off_axis_deg: 16.840651863236204
    tremor: 0.048392218054256475
  label: front
- name: cylinder-front-11
  object:
    shape: cylinder
    mass: 0.057010340818548874
  grasp_force: 1.7891309870699665
  sensor_noise: 0.6865540080330317
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.664582922119383
    onset: 0.5
    duration: 1.3499862135696952
    rise: 0.2918558333742358
    off_axis_deg: 11.339190936705242
    tremor: 0.011761492771102215
  label: front
- name: cylinder-front-12
  object:
    shape: cylinder
    mass: 0.09380267854618934
  grasp_force: 2.2952012656712797
  sensor_noise: 1.2721235412735041
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.880454650058372
    onset: 0.5
    duration: 2.0429517541269697
    rise: 0.7699931360221375
    off_axis_deg: 2.8586506522696187
    tremor: 0.05280999666226445
  label: front
- name: cylinder-front-13
  object:
    shape: cylinder
    mass: 0.05094578616553183
  grasp_force: 2.2371266001058676
  sensor_noise: 1.8374626022000546
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.4148926489976787
    onset: 0.5
    duration: 1.5867955002399463
    rise: 0.3083278946046861
    off_axis_deg: 4.801699865301505
    tremor: 0.06741543901397751
  label: front
- name: cylinder-front-14
  object:
    shape: cylinder
    mass: 0.07044711919715724
  grasp_force: 2.0882949896528156
  sensor_noise: 1.1825323290523642
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.165744631560814
    onset: 0.5
    duration: 2.0478790678918166
    rise: 0.6849125542126762
    off_axis_deg: 7.303305437917449
    tremor: 0.028614432946237542
  label: front
- name: cylinder-front-15
  object:
    shape: cylinder
    mass: 0.05455876350456082
  grasp_force: 2.239712515410296
  sensor_noise: 0.6762441080378784
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.1363866130778173
    onset: 0.5
    duration: 1.6722766150584647
    rise: 0.4131937834614482
    off_axis_deg: 19.19409147630872
    tremor: 0.04285907739592816
  label: front
- name: cylinder-front-16
  object:
    shape: cylinder
    mass: 0.04209139299217716
  grasp_force: 1.9116045560306756
  sensor_noise: 1.4925760601055165
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.078848694183149
    onset: 0.5
    duration: 1.3332395658331393
    rise: 0.2968805139577895
    off_axis_deg: 0.8999255939770867
    tremor: 0.06265919258363288
  label: front
- name: cylinder-front-17
  object:
    shape: cylinder
    mass: 0.057398514971766346
  grasp_force: 1.8087762350398662
  sensor_noise: 1.4861421071381695
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.2980192751193824
    onset: 0.5
    duration: 1.336013223621696
    rise: 0.46403867550104033
    off_axis_deg: 19.753894753114164
    tremor: 0.04747097368760987
  label: front
- name: cylinder-front-18
  object:
    shape: cylinder
    mass: 0.06659780992553495
  grasp_force: 2.0521212314645108
  sensor_noise: 1.1799722063380642
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.464505870502476
    onset: 0.5
    duration: 1.6850484030290476
    rise: 0.6735606805677119
    off_axis_deg: 18.612566044781197
    tremor: 0.023618559067281754
  label: front
- name: cylinder-front-19
  object:
    shape: cylinder
    mass: 0.07816747212617678
  grasp_force: 2.265902608515028
  sensor_noise: 1.5463583234401876
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.4870037123039337
    onset: 0.5
    duration: 1.6315345803632986
    rise: 0.2322680226759345
    off_axis_deg: 1.0516323608919098
    tremor: 0.016060989223995917
  label: front
- name: cylinder-front-20
  object:
    shape: cylinder
    mass: 0.06460620963667238
  grasp_force: 1.933728626239743
  sensor_noise: 1.9711068224901622
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.7079739791220785
    onset: 0.5
    duration: 1.4947506405753748
    rise: 0.25150368142926094
    off_axis_deg: 2.2445024974033134
    tremor: 0.049408330582781046
  label: front
- name: cylinder-front-21
  object:
    shape: cylinder
    mass: 0.07786056665662133
  grasp_force: 2.031307546958613
  sensor_noise: 1.1328995815665635
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.481220281389848
    onset: 0.5
    duration: 1.5525599166365343
    rise: 0.4813203901189874
    off_axis_deg: 6.959579688792317
    tremor: 0.024473518263030396
  label: front
- name: cylinder-front-22
  object:
    shape: cylinder
    mass: 0.05034723734485092
  grasp_force: 2.037343712609451
  sensor_noise: 1.4097009549462833
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.0322166511618476
    onset: 0.5
    duration: 1.8946562911959408
    rise: 0.5270216843512181
    off_axis_deg: 18.25969561748656
    tremor: 0.004991527219957179
  label: front
- name: cylinder-front-23
  object:
    shape: cylinder
    mass: 0.06432151501262029
  grasp_force: 1.9821405592443346
  sensor_noise: 0.6484842884516575
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.670959930268895
    onset: 0.5
    duration: 1.2281448357399918
    rise: 0.39976536071571356
    off_axis_deg: 8.651973676914519
    tremor: 0.008158227390282127
  label: front
- name: cylinder-front-24
  object:
    shape: cylinder
    mass: 0.06434183608175975
  grasp_force: 1.8193975911444435
  sensor_noise: 0.6526139553948167
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.0587659974932584
    onset: 0.5
    duration: 1.0405477477858494
    rise: 0.23848719537862628
    off_axis_deg: 7.944628907986894
    tremor: 0.004827220375046375
  label: front
- name: cylinder-front-25
  object:
    shape: cylinder
    mass: 0.08131180516572115
  grasp_force: 2.089555275398394
  sensor_noise: 0.730237963187609
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.8954963017531408
    onset: 0.5
    duration: 1.307890157415679
    rise: 0.4182677884266311
    off_axis_deg: 16.256463297931134
    tremor: 0.05291882105534648
  label: front
- name: cylinder-front-26
  object:
    shape: cylinder
    mass: 0.09648028286105574
  grasp_force: 2.0611095788944294
  sensor_noise: 0.5668853763894983
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.7544471592351276
    onset: 0.5
    duration: 1.5738907234791164
    rise: 0.44547466695300325
    off_axis_deg: 7.434972080575704
    tremor: 0.02004739887987485
  label: front
- name: cylinder-front-27
  object:
    shape: cylinder
    mass: 0.08139327755861592
  grasp_force: 1.7933528744133438
  sensor_noise: 1.6453131817753002
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.309888108764936
    onset: 0.5
    duration: 1.813829279951424
    rise: 0.36858648935683824
    off_axis_deg: 11.863298134580763
    tremor: 0.06951675819853571
  label: front
- name: cylinder-front-28
  object:
    shape: cylinder
    mass: 0.045362541621555307
  grasp_force: 2.006187271578176
  sensor_noise: 1.4815365470317703
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.7845978243344236
    onset: 0.5
    duration: 1.5588598500837558
    rise: 0.2974056927813992
    off_axis_deg: 9.178253214727778
    tremor: 0.06353692393754318
  label: front
- name: cylinder-front-29
  object:
    shape: cylinder
    mass: 0.04019197224400277
  grasp_force: 2.2570643091280926
  sensor_noise: 0.6364531006877762
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.6250064848307968
    onset: 0.5
    duration: 1.470404467147219
    rise: 0.6621554359037991
    off_axis_deg: 11.945782483201546
    tremor: 0.043935882466417255
  label: front
- name: cylinder-front-30
  object:
    shape: cylinder
    mass: 0.08463841202527012
  grasp_force: 2.2169243365459286
  sensor_noise: 1.1990829771994687
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.3522044623638085
    onset: 0.5
    duration: 1.5486738238194717
    rise: 0.5151907508282618
    off_axis_deg: 16.02005317899452
    tremor: 0.06102759605602587
  label: front
- name: cylinder-front-31
  object:
    shape: cylinder
    mass: 0.04952647461421478
  grasp_force: 2.1143364525103063
  sensor_noise: 0.8217333734710566
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.297108074927953
    onset: 0.5
    duration: 1.4786009295296751
    rise: 0.3704888743088064
    off_axis_deg: 11.557900780931307
    tremor: 0.018911859761584725
  label: front
- name: cylinder-front-32
  object:
    shape: cylinder
    mass: 0.0855096797444814
  grasp_force: 1.7668963701203408
  sensor_noise: 0.5115812535784112
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.011204709849071
    onset: 0.5
    duration: 1.7190904005777186
    rise: 0.32360817838401645
    off_axis_deg: 6.796849261688194
    tremor: 0.0069996054131216835
  label: front
- name: cylinder-front-33
  object:
    shape: cylinder
    mass: 0.09919334597153512
  grasp_force: 2.1094717705319104
  sensor_noise: 0.9246131427536912
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.6001387259439603
    onset: 0.5
    duration: 1.2147910012977143
    rise: 0.33670161498967244
    off_axis_deg: 14.379421427628468
    tremor: 0.009256645320150891
  label: front
- name: cylinder-front-34
  object:
    shape: cylinder
    mass: 0.08077627785874916
  grasp_force: 1.9412768287528925
  sensor_noise: 1.4412172596658859
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.4681495956769828
    onset: 0.5
    duration: 1.2209464063904127
    rise: 0.42068266070976457
    off_axis_deg: 16.682593624048412
    tremor: 0.06613750341012786
  label: front
- name: cylinder-front-35
  object:
    shape: cylinder
    mass: 0.04780993357913022
  grasp_force: 1.8651431923948032
  sensor_noise: 1.1831120998005948
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.4684066020398214
    onset: 0.5
    duration: 1.9527606241941335
    rise: 0.7620977278546597
    off_axis_deg: 0.16220842782973088
    tremor: 0.0047459188591797655
  label: front
- name: cylinder-front-36
  object:
    shape: cylinder
    mass: 0.08428018693141548
  grasp_force: 2.0077375819772287
  sensor_noise: 0.5984552244391104
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.812545768982925
    onset: 0.5
    duration: 2.0650138193877847
    rise: 0.6337042864010907
    off_axis_deg: 19.760814162764262
    tremor: 0.07596759148159027
  label: front
- name: cylinder-front-37
  object:
    shape: cylinder
    mass: 0.050933170601682114
  grasp_force: 2.0553678719012316
  sensor_noise: 1.8164347815428241
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.27035630382413
    onset: 0.5
    duration: 1.557939767735666
    rise: 0.5752842140580936
    off_axis_deg: 13.417302384350974
    tremor: 0.03039123849236761
  label: front
- name: cylinder-front-38
  object:
    shape: cylinder
    mass: 0.04980709527252616
  grasp_force: 2.039317546599121
  sensor_noise: 1.780035084073985
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.0560234071417063
    onset: 0.5
    duration: 1.543117944829938
    rise: 0.6082503304332931
    off_axis_deg: 2.210025185137372
    tremor: 0.021985362435217787
  label: front
- name: cylinder-front-39
  object:
    shape: cylinder
    mass: 0.07548175297961449
  grasp_force: 2.2464899372457916
  sensor_noise: 0.9030000441201022
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.798491860491305
    onset: 0.5
    duration: 1.70455252059941
    rise: 0.6482168624015552
    off_axis_deg: 15.481770553402463
    tremor: 0.07938879478619577
  label: front
- name: cylinder-front-40
  object:
    shape: cylinder
    mass: 0.054623634332140174
  grasp_force: 2.028678494051501
  sensor_noise: 1.8128224523417276
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.3032532160825148
    onset: 0.5
    duration: 1.5297155898736416
    rise: 0.2828869220083809
    off_axis_deg: 11.879783051035224
    tremor: 0.07252626385322208
  label: front
- name: cylinder-front-41
  object:
    shape: cylinder
    mass: 0.07949593265739331
  grasp_force: 2.2441828813744884
  sensor_noise: 1.2831837117785412
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.293187893067561
    onset: 0.5
    duration: 1.6644817150106632
    rise: 0.5757228764270912
    off_axis_deg: 8.118951863370768
    tremor: 0.055934746638756944
  label: front
- name: cylinder-front-42
  object:
    shape: cylinder
    mass: 0.04362560392596917
  grasp_force: 1.9772079410071832
  sensor_noise: 0.7239456258803358
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.0538680765658226
    onset: 0.5
    duration: 1.315121780820415
    rise: 0.4794089028899093
    off_axis_deg: 10.72776787965938
    tremor: 0.024431379146255833
  label: front
- name: cylinder-front-43
  object:
    shape: cylinder
    mass: 0.08233234409570939
  grasp_force: 2.0355718929367734
  sensor_noise: 1.2289359761787557
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.197417667155698
    onset: 0.5
    duration: 2.170103020824148
    rise: 0.7150220859993903
    off_axis_deg: 1.6905330732009882
    tremor: 0.003856372394932297
  label: front
- name: cylinder-front-44
  object:
    shape: cylinder
    mass: 0.0977060457217418
  grasp_force: 1.7973034930686764
  sensor_noise: 1.1930144340541302
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.0744904447928425
    onset: 0.5
    duration: 1.5773741236637175
    rise: 0.4186717478064072
    off_axis_deg: 17.62539989098221
    tremor: 0.0339452609390272
  label: front
- name: cylinder-front-45
  object:
    shape: cylinder
    mass: 0.07778327734211182
  grasp_force: 2.2732361490178445
  sensor_noise: 1.174556370483561
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.933958960059746
    onset: 0.5
    duration: 1.7530033895146684
    rise: 0.3952089503170353
    off_axis_deg: 13.769998492573341
    tremor: 0.07703800310102969
  label: front
- name: cylinder-front-46
  object:
    shape: cylinder
    mass: 0.06028699647369909
  grasp_force: 2.261711973590077
  sensor_noise: 1.070999172403389
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.5775807223794587
    onset: 0.5
    duration: 1.665469678269056
    rise: 0.20882584073451493
    off_axis_deg: 4.770409337051098
    tremor: 0.07192611481522199
  label: front
- name: cylinder-front-47
  object:
    shape: cylinder
    mass: 0.09045254248957726
  grasp_force: 1.891433702897097
  sensor_noise: 1.6757035355538301
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.506495111361916
    onset: 0.5
    duration: 1.5451323509892463
    rise: 0.39518766625501855
    off_axis_deg: 4.140971181587529
    tremor: 0.034389654213929595
  label: front
- name: cylinder-up-0
  object:
    shape: cylinder
    mass: 0.06405065518313166
  grasp_force: 1.7476316525313642
  sensor_noise: 1.8184396939060052
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.2890109627498174
    onset: 0.5
    duration: 1.8450581301092766
    rise: 0.37743143478642904
    off_axis_deg: 7.950956404896425
    tremor: 0.03165251773463945
  label: up
- name: cylinder-up-1
  object:
    shape: cylinder
    mass: 0.09048256605454114
  grasp_force: 1.9072825859368348
  sensor_noise: 1.929592270803646
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.5135028117298477
    onset: 0.5
    duration: 1.5086974288725927
    rise: 0.485633684898204
    off_axis_deg: 6.205349619234795
    tremor: 0.07798930525737906
  label: up
- name: cylinder-up-2
  object:
    shape: cylinder
    mass: 0.06925566939373835
  grasp_force: 1.740305193385438
  sensor_noise: 0.6168266429915323
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.59509139823342
    onset: 0.5
    duration: 2.1393093738886435
    rise: 0.667430305970673
    off_axis_deg: 1.443877027428515
    tremor: 0.02017749893846399
  label: up
- name: cylinder-up-3
  object:
    shape: cylinder
    mass: 0.08976023962003019
  grasp_force: 2.1938984413252105
  sensor_noise: 1.7362322816961824
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.052615823277186
    onset: 0.5
    duration: 1.6212668026792088
    rise: 0.3032701356076509
    off_axis_deg: 18.08321161074453
    tremor: 0.03566573831461903
  label: up
- name: cylinder-up-4
  object:
    shape: cylinder
    mass: 0.07893868217579736
  grasp_force: 1.8208085388962387
  sensor_noise: 1.6165634246260936
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.429307356913133
    onset: 0.5
    duration: 1.481429909045538
    rise: 0.21004376697706859
    off_axis_deg: 6.279232028266694
    tremor: 0.015989518228845343
  label: up
- name: cylinder-up-5
  object:
    shape: cylinder
    mass: 0.06831393089243404
  grasp_force: 2.14489671451833
  sensor_noise: 1.891615632460276
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.1622063204021433
    onset: 0.5
    duration: 1.7866703358939464
    rise: 0.7783090380246274
    off_axis_deg: 2.4904543693439507
    tremor: 0.05823815518894081
  label: up
- name: cylinder-up-6
  object:
    shape: cylinder
    mass: 0.0757445361286444
  grasp_force: 1.8315474978961108
  sensor_noise: 1.3029065573439267
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.176485806709428
    onset: 0.5
    duration: 1.2947690854284863
    rise: 0.43588585364328547
    off_axis_deg: 3.828401698431203
    tremor: 0.014411979688031167
  label: up
- name: cylinder-up-7
  object:
    shape: cylinder
    mass: 0.06881453707466335
  grasp_force: 1.8973315750181936
  sensor_noise: 1.3888773661574518
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.367799194551464
    onset: 0.5
    duration: 1.7709884875785151
    rise: 0.491484892046699
    off_axis_deg: 11.458389336303735
    tremor: 0.010010959930540882
  label: up
- name: cylinder-up-8
  object:
    shape: cylinder
    mass: 0.06260375986338097
  grasp_force: 2.0630680790713867
  sensor_noise: 1.433274695821599
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.746095270346434
    onset: 0.5
    duration: 1.856507248595358
    rise: 0.4757573565401311
    off_axis_deg: 10.545540850835533
    tremor: 0.051195772288209415
  label: up
- name: cylinder-up-9
  object:
    shape: cylinder
    mass: 0.09192202176147456
  grasp_force: 1.7275519291373393
  sensor_noise: 0.6805227403044646
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.4090152124062514
    onset: 0.5
    duration: 1.4420283820676085
    rise: 0.6383200623302796
    off_axis_deg: 19.553360967741497
    tremor: 0.003743603912112663
  label: up
- name: cylinder-up-10
  object:
    shape: cylinder
    mass: 0.09164171503286753
  grasp_force: 2.288300725197378
  sensor_noise: 1.0853286773431279
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.4543554687329432
    onset: 0.5
    duration: 2.0702400635884692
    rise: 0.5725101435936297
    off_axis_deg: 17.893953700791158
    tremor: 0.02336498725526819
  label: up
- name: cylinder-up-11
  object:
    shape: cylinder
    mass: 0.04446171845434888
  grasp_force: 2.1655241200876145
  sensor_noise: 1.9992735639715575
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.576228442422298
    onset: 0.5
    duration: 1.6918907019864835
    rise: 0.28855571422246495
    off_axis_deg: 4.222908983120767
    tremor: 0.014655804427995767
  label: up
- name: cylinder-up-12
  object:
    shape: cylinder
    mass: 0.05205054240333023
  grasp_force: 1.8684325869387668
  sensor_noise: 1.1311809990975732
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.2834871674064683
    onset: 0.5
    duration: 1.5259792853205505
    rise: 0.32456624099614806
    off_axis_deg: 11.939708289386983
    tremor: 0.07994515968889973
  label: up
- name: cylinder-up-13
  object:
    shape: cylinder
    mass: 0.04915308998607553
  grasp_force: 2.238090279336146
  sensor_noise: 0.8634598863235354
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.544047864470796
    onset: 0.5
    duration: 1.5243125831139708
    rise: 0.32390910951854135
    off_axis_deg: 13.93873474791733
    tremor: 0.07180191820678816
  label: up
- name: cylinder-up-14
  object:
    shape: cylinder
    mass: 0.08589879795015631
  grasp_force: 2.152667794380058
  sensor_noise: 1.0061166829269674
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.00469458984526
    onset: 0.5
    duration: 1.4622885489771655
    rise: 0.3907338190508032
    off_axis_deg: 3.827019740359745
    tremor: 0.05845144586481557
  label: up
- name: cylinder-up-15
  object:
    shape: cylinder
    mass: 0.08645061076090324
  grasp_force: 2.248361492799982
  sensor_noise: 1.4783267385158934
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.4356393559724134
    onset: 0.5
    duration: 1.5898085031645883
    rise: 0.5080336925572089
    off_axis_deg: 16.455061084246346
    tremor: 0.058666111383721964
  label: up
- name: cylinder-up-16
  object:
    shape: cylinder
    mass: 0.04616184528425165
  grasp_force: 2.0556766821844166
  sensor_noise: 1.8405284838306561
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.5157825484421923
    onset: 0.5
    duration: 2.0835394462649384
    rise: 0.7066989227140577
    off_axis_deg: 16.87993007153561
    tremor: 0.04957837163621699
  label: up
- name: cylinder-up-17
  object:
    shape: cylinder
    mass: 0.09261007197792132
  grasp_force: 1.7875484997367783
  sensor_noise: 1.905586109458763
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.616309492738433
    onset: 0.5
    duration: 2.068048746807005
    rise: 0.7085175433684261
    off_axis_deg: 10.061466448964286
    tremor: 0.06328529683845838
  label: up
- name: cylinder-up-18
  object:
    shape: cylinder
    mass: 0.05952836332608541
  grasp_force: 2.093636704514579
  sensor_noise: 0.6047733469942764
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.856848550604461
    onset: 0.5
    duration: 2.2227463787151054
    rise: 0.7885632011026915
    off_axis_deg: 13.160115033126822
    tremor: 0.05442011148441698
  label: up
- name: cylinder-up-19
  object:
    shape: cylinder
    mass: 0.0940463731407318
  grasp_force: 2.2976491244462682
  sensor_noise: 1.0580113846880514
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.006973580831722
    onset: 0.5
    duration: 1.5148991495002
    rise: 0.377688439042911
    off_axis_deg: 19.990067962371057
    tremor: 0.04498246524527125
  label: up
- name: cylinder-up-20
  object:
    shape: cylinder
    mass: 0.04650465174734071
  grasp_force: 1.7263765636670994
  sensor_noise: 1.625176981264869
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.1077184341098207
    onset: 0.5
    duration: 1.6805738257510514
    rise: 0.4075578561642285
    off_axis_deg: 4.826365850498759
    tremor: 0.029924715904821576
  label: up
- name: cylinder-up-21
  object:
    shape: cylinder
    mass: 0.06274399700502001
  grasp_force: 2.1678703449181063
  sensor_noise: 1.5796252138196194
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.1169509938152284
    onset: 0.5
    duration: 2.2496821308391994
    rise: 0.7524069877623343
    off_axis_deg: 10.83995623615081
    tremor: 0.02900021811419812
  label: up
- name: cylinder-up-22
  object:
    shape: cylinder
    mass: 0.09646709870358923
  grasp_force: 1.8062955600516064
  sensor_noise: 1.9413613245146102
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.6384609476329195
    onset: 0.5
    duration: 1.3918722439726892
    rise: 0.2131557086227514
    off_axis_deg: 5.411281517148576
    tremor: 0.05833583852164101
  label: up
- name: cylinder-up-23
  object:
    shape: cylinder
    mass: 0.07553334206755465
  grasp_force: 1.8501819368793817
  sensor_noise: 1.1760423677525935
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.6234567700104705
    onset: 0.5
    duration: 1.044897374929285
    rise: 0.20914336947498224
    off_axis_deg: 6.375493437802318
    tremor: 0.07251947569282888
  label: up
- name: cylinder-up-24
  object:
    shape: cylinder
    mass: 0.07108096212322539
  grasp_force: 2.027020986791121
  sensor_noise: 1.4742918275310188
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.2904638225432357
    onset: 0.5
    duration: 1.5025258703500504
    rise: 0.6196675787017429
    off_axis_deg: 12.396209834658832
    tremor: 0.03760751402898757
  label: up
- name: cylinder-up-25
  object:
    shape: cylinder
    mass: 0.07666931733440147
  grasp_force: 2.2739293732550863
  sensor_noise: 1.354472065813584
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.3479752373270233
    onset: 0.5
    duration: 1.7330636828472405
    rise: 0.31792445401940184
    off_axis_deg: 5.219573064389548
    tremor: 0.024399685052781752
  label: up
- name: cylinder-up-26
  object:
    shape: cylinder
    mass: 0.09659062296331902
  grasp_force: 1.9874470152298525
  sensor_noise: 1.5269893222271238
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.429614872117153
    onset: 0.5
    duration: 1.5755327276347306
    rise: 0.7600801114445472
    off_axis_deg: 10.022159069517055
    tremor: 0.05471888369396743
  label: up
- name: cylinder-up-27
  object:
    shape: cylinder
    mass: 0.048275093905835814
  grasp_force: 1.8071314322077972
  sensor_noise: 1.6628966458761396
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.930501671385427
    onset: 0.5
    duration: 1.4825851286325442
    rise: 0.6428777766327461
    off_axis_deg: 1.0098326469871965
    tremor: 0.07912765820476388
  label: up
- name: cylinder-up-28
  object:
    shape: cylinder
    mass: 0.0822936870936905
  grasp_force: 1.7585827497597832
  sensor_noise: 1.4933854334175458
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.7445081868750956
    onset: 0.5
    duration: 1.9687047167859322
    rise: 0.587992996517872
    off_axis_deg: 14.610993542129762
    tremor: 0.04416636184280476
  label: up
- name: cylinder-up-29
  object:
    shape: cylinder
    mass: 0.06255886191084445
  grasp_force: 1.8189074602616215
  sensor_noise: 1.9763092537188167
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.085067776077328
    onset: 0.5
    duration: 1.7239484321435945
    rise: 0.4683392435238429
    off_axis_deg: 13.499593933964054
    tremor: 0.04757937377305403
  label: up
- name: cylinder-up-30
  object:
    shape: cylinder
    mass: 0.09266536810426693
  grasp_force: 2.0643195200671673
  sensor_noise: 1.0728353626761722
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.4827485490711974
    onset: 0.5
    duration: 1.4015165536098442
    rise: 0.2558668820348588
    off_axis_deg: 5.2218411469168124
    tremor: 0.011494011465570244
  label: up
- name: cylinder-up-31
  object:
    shape: cylinder
    mass: 0.08985477589717342
  grasp_force: 1.972560072550277
  sensor_noise: 1.5927450409279977
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.2162340197533554
    onset: 0.5
    duration: 2.180217654541205
    rise: 0.7108314186069751
    off_axis_deg: 11.081602518910923
    tremor: 0.026388233179897806
  label: up
- name: cylinder-up-32
  object:
    shape: cylinder
    mass: 0.06916051972100509
  grasp_force: 1.8340145445433966
  sensor_noise: 0.998382528238708
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.773767149994221
    onset: 0.5
    duration: 1.6810080716214195
    rise: 0.5657560855967307
    off_axis_deg: 5.669438532276308
    tremor: 0.062359775101561724
  label: up
- name: cylinder-up-33
  object:
    shape: cylinder
    mass: 0.0544019124893802
  grasp_force: 2.13766823609591
  sensor_noise: 0.5198590758867463
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.8939951037662066
    onset: 0.5
    duration: 1.547427806590282
    rise: 0.4631095443600154
    off_axis_deg: 10.378054207967205
    tremor: 0.06761840728012414
  label: up
- name: cylinder-up-34
  object:
    shape: cylinder
    mass: 0.07137674582442918
  grasp_force: 2.190287512329154
  sensor_noise: 1.5945002511054447
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.193345508372587
    onset: 0.5
    duration: 1.2280526708636974
    rise: 0.31765882482227153
    off_axis_deg: 15.576140301461972
    tremor: 0.007704517892665735
  label: up
- name: cylinder-up-35
  object:
    shape: cylinder
    mass: 0.09138618212944755
  grasp_force: 2.032964510236277
  sensor_noise: 1.1462554361871304
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.151046569712055
    onset: 0.5
    duration: 1.7714255836397061
    rise: 0.5377198355326572
    off_axis_deg: 10.850706832222876
    tremor: 0.024481939993128244
  label: up
- name: cylinder-up-36
  object:
    shape: cylinder
    mass: 0.09391692324441363
  grasp_force: 2.07008909338728
  sensor_noise: 1.9931613899210499
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.765558719349155
    onset: 0.5
    duration: 1.516390646500552
    rise: 0.2783398810506328
    off_axis_deg: 13.57833837820447
    tremor: 0.07529711501128357
  label: up
- name: cylinder-up-37
  object:
    shape: cylinder
    mass: 0.043747827498839736
  grasp_force: 1.8134176568815221
  sensor_noise: 1.356009396888472
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.0657595540797957
    onset: 0.5
    duration: 1.3825939038449908
    rise: 0.378719735765907
    off_axis_deg: 13.812449840876667
    tremor: 0.05459798037209911
  label: up
- name: cylinder-up-38
  object:
    shape: cylinder
    mass: 0.04146083907985435
  grasp_force: 1.8940263294613524
  sensor_noise: 1.7856344375958504
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.4767218684897765
    onset: 0.5
    duration: 2.073289715309883
    rise: 0.5916484462801408
    off_axis_deg: 6.5735351595656955
    tremor: 0.006659072222706648
  label: up
- name: cylinder-up-39
  object:
    shape: cylinder
    mass: 0.0772016551660854
  grasp_force: 2.0840801218245133
  sensor_noise: 1.3221363942488942
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.7219462085064556
    onset: 0.5
    duration: 1.6201023380576647
    rise: 0.7726409563692596
    off_axis_deg: 12.952793244723022
    tremor: 0.005318977968535377
  label: up
- name: cylinder-up-40
  object:
    shape: cylinder
    mass: 0.0742259303196587
  grasp_force: 2.001599555887353
  sensor_noise: 0.5043309488007872
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.6741758010532877
    onset: 0.5
    duration: 1.341468529099687
    rise: 0.3179105398002007
    off_axis_deg: 2.6584344177918617
    tremor: 0.0493467065241114
  label: up
- name: cylinder-up-41
  object:
    shape: cylinder
    mass: 0.09659432306370305
  grasp_force: 1.7234625705768205
  sensor_noise: 1.6559631400373285
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.086387776991857
    onset: 0.5
    duration: 1.767472396084627
    rise: 0.4118034134404551
    off_axis_deg: 18.63383067924163
    tremor: 0.07852819495305022
  label: up
- name: cylinder-up-42
  object:
    shape: cylinder
    mass: 0.0959889072264763
  grasp_force: 1.774744771639285
  sensor_noise: 0.5169408621323823
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.056227596488213
    onset: 0.5
    duration: 1.5528369455864648
    rise: 0.6485361623662882
    off_axis_deg: 11.454029649763287
    tremor: 0.05152745071672105
  label: up
- name: cylinder-up-43
  object:
    shape: cylinder
    mass: 0.06294684457002026
  grasp_force: 1.8014464197925995
  sensor_noise: 1.0098499483305772
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.0307164840904504
    onset: 0.5
    duration: 1.361968415538618
    rise: 0.36896985735756727
    off_axis_deg: 4.972718404528658
    tremor: 0.05405105214751029
  label: up
- name: cylinder-up-44
  object:
    shape: cylinder
    mass: 0.07824234981948973
  grasp_force: 2.105374880002801
  sensor_noise: 0.939471909213095
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.4817559730118095
    onset: 0.5
    duration: 1.8919171921652296
    rise: 0.5567442694139637
    off_axis_deg: 18.79885646811408
    tremor: 0.06120687532454812
  label: up
- name: cylinder-up-45
  object:
    shape: cylinder
    mass: 0.08388229414890802
  grasp_force: 2.043062573240906
  sensor_noise: 1.6438070763303294
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.030300410185828
    onset: 0.5
    duration: 1.8235427219546485
    rise: 0.4784836154668201
    off_axis_deg: 10.34011940684698
    tremor: 0.07401296791054886
  label: up
- name: cylinder-up-46
  object:
    shape: cylinder
    mass: 0.07520242497620816
  grasp_force: 2.0203967198003463
  sensor_noise: 0.5582060048320088
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.874645595413065
    onset: 0.5
    duration: 1.439901007113002
    rise: 0.3326843205770649
    off_axis_deg: 18.514112952271667
    tremor: 0.0492149487315556
  label: up
- name: cylinder-up-47
  object:
    shape: cylinder
    mass: 0.05583494601746477
  grasp_force: 1.8470560928304605
  sensor_noise: 0.9372966886945044
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.1264496988362867
    onset: 0.5
    duration: 1.1894859301401488
    rise: 0.3302611620767316
    off_axis_deg: 11.568183437205375
    tremor: 0.034317452144340524
  label: up
- name: cylinder-down-0
  object:
    shape: cylinder
    mass: 0.09273005890827647
  grasp_force: 2.234448127837058
  sensor_noise: 0.9457285919056729
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.687933102198038
    onset: 0.5
    duration: 1.4689101229578299
    rise: 0.31448040065074784
    off_axis_deg: 14.219566504879872
    tremor: 0.07765800645741948
  label: down
- name: cylinder-down-1
  object:
    shape: cylinder
    mass: 0.09369883412160748
  grasp_force: 1.938139860946822
  sensor_noise: 1.3236206211332306
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.516430374673272
    onset: 0.5
    duration: 1.4225749358764603
    rise: 0.5486838071080116
    off_axis_deg: 16.31462116791145
    tremor: 0.0210065680071895
  label: down
- name: cylinder-down-2
  object:
    shape: cylinder
    mass: 0.046450006446067366
  grasp_force: 2.288094912140423
  sensor_noise: 1.0209475542115498
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.4536859607137766
    onset: 0.5
    duration: 1.6521817298533337
    rise: 0.6487073983001237
    off_axis_deg: 10.866421304371467
    tremor: 0.018635736715233577
  label: down
- name: cylinder-down-3
  object:
    shape: cylinder
    mass: 0.05466544898755669
  grasp_force: 1.7305172577877848
  sensor_noise: 1.5719203401413013
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.0197565486640672
    onset: 0.5
    duration: 1.7546537356945988
    rise: 0.7528134215236937
    off_axis_deg: 17.3961618036765
    tremor: 0.04807688869076219
  label: down
- name: cylinder-down-4
  object:
    shape: cylinder
    mass: 0.04771434188076985
  grasp_force: 1.844237209503484
  sensor_noise: 0.8111714030495578
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.5143835252747708
    onset: 0.5
    duration: 1.1092717267389327
    rise: 0.22030854873235625
    off_axis_deg: 10.075952854033687
    tremor: 0.06145978000205376
  label: down
- name: cylinder-down-5
  object:
    shape: cylinder
    mass: 0.07114641220711643
  grasp_force: 2.0937437582608065
  sensor_noise: 1.8255703833968935
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.3990372911089275
    onset: 0.5
    duration: 1.4872910945706421
    rise: 0.6684947402439154
    off_axis_deg: 18.596993323555992
    tremor: 0.020862315769805653
  label: down
- name: cylinder-down-6
  object:
    shape: cylinder
    mass: 0.09179488524291207
  grasp_force: 1.8046966460760028
  sensor_noise: 1.8189953693135306
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.1156503804682472
    onset: 0.5
    duration: 1.9565132193979013
    rise: 0.46419100638922456
    off_axis_deg: 2.3374303726936763
    tremor: 0.001891344697892956
  label: down
- name: cylinder-down-7
  object:
    shape: cylinder
    mass: 0.0880517456345267
  grasp_force: 1.895669958023865
  sensor_noise: 0.5475393800205903
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.6283581703709786
    onset: 0.5
    duration: 1.0810462383614294
    rise: 0.2072831404775351
    off_axis_deg: 7.043387833565394
    tremor: 0.05492015798035214
  label: down
- name: cylinder-down-8
  object:
    shape: cylinder
    mass: 0.09705813805317559
  grasp_force: 1.8760912909854155
  sensor_noise: 1.3633213088660763
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.177259997195908
    onset: 0.5
    duration: 1.76798672421031
    rise: 0.6224513252749838
    off_axis_deg: 15.823178813706566
    tremor: 0.03694038720793209
  label: down
- name: cylinder-down-9
  object:
    shape: cylinder
    mass: 0.08459253659148355
  grasp_force: 2.080681486355922
  sensor_noise: 1.196888844546429
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.2503912692075643
    onset: 0.5
    duration: 1.7737471894653398
    rise: 0.7222259755295573
    off_axis_deg: 9.654973506912956
    tremor: 0.004898002881137753
  label: down
- name: cylinder-down-10
  object:
    shape: cylinder
    mass: 0.07549919327741703
  grasp_force: 1.714522657747365
  sensor_noise: 1.7995030097170441
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.5527508207508
    onset: 0.5
    duration: 1.313662508202682
    rise: 0.4090959732172055
    off_axis_deg: 14.3249658592738
    tremor: 0.04684107963053077
  label: down
- name: cylinder-down-11
  object:
    shape: cylinder
    mass: 0.07400832994704831
  grasp_force: 2.243926914598414
  sensor_noise: 0.6301363832715281
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.121987696556377
    onset: 0.5
    duration: 1.7283231164655422
    rise: 0.7506456480992834
    off_axis_deg: 13.693807623921002
    tremor: 0.03305509290170089
  label: down
- name: cylinder-down-12
  object:
    shape: cylinder
    mass: 0.04804573404003298
  grasp_force: 2.0348206122515875
  sensor_noise: 1.813950892965939
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.609736483600781
    onset: 0.5
    duration: 1.1307136905776887
    rise: 0.2053049399997742
    off_axis_deg: 14.172704037933716
    tremor: 0.06296825286231814
  label: down
- name: cylinder-down-13
  object:
    shape: cylinder
    mass: 0.048496155809915745
  grasp_force: 2.206701029860429
  sensor_noise: 0.9684177662413558
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.5151993043225338
    onset: 0.5
    duration: 1.781302561979149
    rise: 0.6499201881309722
    off_axis_deg: 12.98478082590232
    tremor: 0.0396005322721143
  label: down
- name: cylinder-down-14
  object:
    shape: cylinder
    mass: 0.08135630005649094
  grasp_force: 2.1651711140497873
  sensor_noise: 1.8925841473559788
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.7038006742110814
    onset: 0.5
    duration: 1.927117042883213
    rise: 0.5894381480244967
    off_axis_deg: 8.474866546417807
    tremor: 0.05588741337854409
  label: down
- name: cylinder-down-15
  object:
    shape: cylinder
    mass: 0.08135201378865264
  grasp_force: 2.2323747335159405
  sensor_noise: 1.3839057236601051
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.6249910966165837
    onset: 0.5
    duration: 1.5721181878496258
    rise: 0.33768447223273335
    off_axis_deg: 11.416213696340305
    tremor: 0.015490169464785257
  label: down
- name: cylinder-down-16
  object:
    shape: cylinder
    mass: 0.08944193300575295
  grasp_force: 2.0476746628719424
  sensor_noise: 1.365202068986943
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.9664887875317465
    onset: 0.5
    duration: 1.3111464654730611
    rise: 0.3230589474727633
    off_axis_deg: 6.706353340976376
    tremor: 0.027351015877405873
  label: down
- name: cylinder-down-17
  object:
    shape: cylinder
    mass: 0.07634170164761822
  grasp_force: 1.9236724182189204
  sensor_noise: 1.8498590240452724
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.922425079477698
    onset: 0.5
    duration: 1.878603946538959
    rise: 0.6504559459227555
    off_axis_deg: 8.606446331125897
    tremor: 0.031429527108144985
  label: down
- name: cylinder-down-18
  object:
    shape: cylinder
    mass: 0.04221263657999796
  grasp_force: 2.12253124988393
  sensor_noise: 0.9736293879832177
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.650442136942181
    onset: 0.5
    duration: 1.1790725744689414
    rise: 0.2136094701156772
    off_axis_deg: 1.8693140258801044
    tremor: 0.059058887371949836
  label: down
- name: cylinder-down-19
  object:
    shape: cylinder
    mass: 0.08628718804286761
  grasp_force: 2.162837831623853
  sensor_noise: 1.4239206731272511
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.1377942033315547
    onset: 0.5
    duration: 1.688210076434191
    rise: 0.21572278017691723
    off_axis_deg: 9.104203910875038
    tremor: 0.023726730308159718
  label: down
- name: cylinder-down-20
  object:
    shape: cylinder
    mass: 0.07344212542604539
  grasp_force: 2.0793859659032687
  sensor_noise: 0.946371146365353
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.366073258939312
    onset: 0.5
    duration: 1.481916900590694
    rise: 0.6649390005187206
    off_axis_deg: 2.008951804519259
    tremor: 0.04004631492371504
  label: down
- name: cylinder-down-21
  object:
    shape: cylinder
    mass: 0.04353641132159574
  grasp_force: 1.8175235029301247
  sensor_noise: 1.8088713056069217
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.369763413487466
    onset: 0.5
    duration: 1.7142757687438945
    rise: 0.7991367445845805
    off_axis_deg: 16.077780733324218
    tremor: 0.04655753514489903
  label: down
- name: cylinder-down-22
  object:
    shape: cylinder
    mass: 0.09969052207257584
  grasp_force: 1.8694711319610553
  sensor_noise: 1.851581240074598
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.8879269684369904
    onset: 0.5
    duration: 1.6427153251403284
    rise: 0.209686617178791
    off_axis_deg: 10.19797421727127
    tremor: 0.0166744614356041
  label: down
- name: cylinder-down-23
  object:
    shape: cylinder
    mass: 0.08199582414247755
  grasp_force: 1.8910358693933964
  sensor_noise: 1.383744642802103
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.3217692914663548
    onset: 0.5
    duration: 1.294147069987487
    rise: 0.44938540146274064
    off_axis_deg: 18.268398873645925
    tremor: 0.0694875999239249
  label: down
- name: cylinder-down-24
  object:
    shape: cylinder
    mass: 0.0674834037016773
  grasp_force: 1.8441314715007837
  sensor_noise: 0.6997572114472017
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.1615286179763507
    onset: 0.5
    duration: 1.579946114742252
    rise: 0.7745512295670796
    off_axis_deg: 12.512383122690673
    tremor: 0.0606052651699586
  label: down
- name: cylinder-down-25
  object:
    shape: cylinder
    mass: 0.05823724138851721
  grasp_force: 2.28797993432595
  sensor_noise: 0.588464706151052
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.415327214209864
    onset: 0.5
    duration: 1.3907772723964282
    rise: 0.2670343389928762
    off_axis_deg: 7.391872928780474
    tremor: 0.055709352486243466
  label: down
- name: cylinder-down-26
  object:
    shape: cylinder
    mass: 0.09573466896132424
  grasp_force: 2.216228251093342
  sensor_noise: 1.5899193993536058
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.2143017114289623
    onset: 0.5
    duration: 1.2983020044384568
    rise: 0.373597927251212
    off_axis_deg: 17.513791226726948
    tremor: 0.05414570702883756
  label: down
- name: cylinder-down-27
  object:
    shape: cylinder
    mass: 0.07454699137024992
  grasp_force: 1.7421003516036424
  sensor_noise: 1.7727388172437246
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.038180516667114
    onset: 0.5
    duration: 1.7417691552926793
    rise: 0.28691209983388366
    off_axis_deg: 7.149095484343297
    tremor: 0.03661189159125446
  label: down
- name: cylinder-down-28
  object:
    shape: cylinder
    mass: 0.09668218084930989
  grasp_force: 1.8784055544294285
  sensor_noise: 1.1784022333330397
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.628707289452016
    onset: 0.5
    duration: 1.5305920591461488
    rise: 0.4287586599479739
    off_axis_deg: 19.818503599664155
    tremor: 0.06443416947654326
  label: down
- name: cylinder-down-29
  object:
    shape: cylinder
    mass: 0.042448139746556195
  grasp_force: 2.06550355261868
  sensor_noise: 0.517632068403945
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.3327171468876813
    onset: 0.5
    duration: 1.4813988535551048
    rise: 0.24698525833567514
    off_axis_deg: 3.4107447613116193
    tremor: 0.03225835077104052
  label: down
- name: cylinder-down-30
  object:
    shape: cylinder
    mass: 0.061630590751234185
  grasp_force: 2.122310832765815
  sensor_noise: 1.1297844557032732
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.301977154663211
    onset: 0.5
    duration: 1.698713982484132
    rise: 0.4307409444359328
    off_axis_deg: 2.2149259363375395
    tremor: 0.043191965641611915
  label: down
- name: cylinder-down-31
  object:
    shape: cylinder
    mass: 0.05348034464096274
  grasp_force: 1.8619323025597663
  sensor_noise: 1.4193270795235045
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.4352957869135743
    onset: 0.5
    duration: 1.8843272724073836
    rise: 0.7191083703150607
    off_axis_deg: 1.5619800531125305
    tremor: 0.0619304026146042
  label: down
- name: cylinder-down-32
  object:
    shape: cylinder
    mass: 0.05040413136530429
  grasp_force: 1.9391061343459075
  sensor_noise: 0.9116316275261437
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.198281850301661
    onset: 0.5
    duration: 1.6394352990319392
    rise: 0.5116181921220118
    off_axis_deg: 8.819906214720515
    tremor: 0.04904828697261786
  label: down
- name: cylinder-down-33
  object:
    shape: cylinder
    mass: 0.08133617766850511
  grasp_force: 2.018954813422904
  sensor_noise: 1.6139023270020614
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.8312827537138268
    onset: 0.5
    duration: 1.5615061809989779
    rise: 0.738560207064278
    off_axis_deg: 15.337978989399033
    tremor: 0.03672118636930852
  label: down
- name: cylinder-down-34
  object:
    shape: cylinder
    mass: 0.08695427808266679
  grasp_force: 2.212135983757326
  sensor_noise: 0.6152992791454235
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.962289956046478
    onset: 0.5
    duration: 1.5550727767463952
    rise: 0.4388871463804422
    off_axis_deg: 9.027221907238738
    tremor: 0.038283809156192436
  label: down
- name: cylinder-down-35
  object:
    shape: cylinder
    mass: 0.09930662218133601
  grasp_force: 1.8439695399648754
  sensor_noise: 0.7447727823058954
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.35772554223275
    onset: 0.5
    duration: 1.4923437071366408
    rise: 0.6604022080100582
    off_axis_deg: 12.266258648790249
    tremor: 0.06858396786817962
  label: down
- name: cylinder-down-36
  object:
    shape: cylinder
    mass: 0.08309004733316896
  grasp_force: 1.7884050456535017
  sensor_noise: 0.7519383204630314
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.4934331853303617
    onset: 0.5
    duration: 1.3852624002694363
    rise: 0.4674997348120225
    off_axis_deg: 10.377063516503313
    tremor: 0.015183586283835622
  label: down
- name: cylinder-down-37
  object:
    shape: cylinder
    mass: 0.044604658243452854
  grasp_force: 1.9941371085536592
  sensor_noise: 1.9092321732927366
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.7951100117055145
    onset: 0.5
    duration: 1.4493833193894965
    rise: 0.2917976722540961
    off_axis_deg: 18.962177436073514
    tremor: 0.036122888731082235
  label: down
- name: cylinder-down-38
  object:
    shape: cylinder
    mass: 0.05264806604893023
  grasp_force: 2.0449275658074884
  sensor_noise: 0.9841579707137164
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.515316213861426
    onset: 0.5
    duration: 1.3730124783370314
    rise: 0.26889573283564705
    off_axis_deg: 19.11673380734104
    tremor: 0.030728997935641742
  label: down
- name: cylinder-down-39
  object:
    shape: cylinder
    mass: 0.049164400620908016
  grasp_force: 1.894112886221313
  sensor_noise: 1.2180580956645486
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.6944174612030554
    onset: 0.5
    duration: 1.6679204579329394
    rise: 0.373804680900345
    off_axis_deg: 15.29968398135873
    tremor: 0.04731028316003212
  label: down
- name: cylinder-down-40
  object:
    shape: cylinder
    mass: 0.06891873394216584
  grasp_force: 1.768678757400495
  sensor_noise: 1.5021529358055734
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.956008246123003
    onset: 0.5
    duration: 1.8070506159968516
    rise: 0.3389363428060411
    off_axis_deg: 17.089588992703565
    tremor: 0.022022834495674177
  label: down
- name: cylinder-down-41
  object:
    shape: cylinder
    mass: 0.06779936807382031
  grasp_force: 1.9668890004681967
  sensor_noise: 1.6543554041119843
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.4095217192621385
    onset: 0.5
    duration: 1.661995462477274
    rise: 0.45064122959654807
    off_axis_deg: 11.400747015448156
    tremor: 0.06750155801369014
  label: down
- name: cylinder-down-42
  object:
    shape: cylinder
    mass: 0.09562279145031827
  grasp_force: 2.214822837129229
  sensor_noise: 1.9852638772325697
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.6531348299230104
    onset: 0.5
    duration: 1.8404251775861038
    rise: 0.5451331144451927
    off_axis_deg: 17.370326239295785
    tremor: 0.05704114607745356
  label: down
- name: cylinder-down-43
  object:
    shape: cylinder
    mass: 0.07466527333631498
  grasp_force: 1.7976025246019143
  sensor_noise: 1.586119573380575
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.8400931630267032
    onset: 0.5
    duration: 2.1533893181726036
    rise: 0.7454506628923983
    off_axis_deg: 11.86660335764227
    tremor: 0.021239903428474437
  label: down
- name: cylinder-down-44
  object:
    shape: cylinder
    mass: 0.09881812522431
  grasp_force: 2.1463457752109703
  sensor_noise: 1.9692878101585332
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.972834042949495
    onset: 0.5
    duration: 1.558104413725255
    rise: 0.566031845514204
    off_axis_deg: 10.57536664654962
    tremor: 0.03074940710754662
  label: down
- name: cylinder-down-45
  object:
    shape: cylinder
    mass: 0.08114894623032311
  grasp_force: 2.2655319111913155
  sensor_noise: 1.336872118622239
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.2629789949873507
    onset: 0.5
    duration: 1.3815841172139414
    rise: 0.20402130878928892
    off_axis_deg: 15.855101123226875
    tremor: 0.046811953484671646
  label: down
- name: cylinder-down-46
  object:
    shape: cylinder
    mass: 0.05202993561820822
  grasp_force: 2.065204355320235
  sensor_noise: 1.8177993828059984
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.378724317209814
    onset: 0.5
    duration: 1.6875353544702782
    rise: 0.5117945700990598
    off_axis_deg: 1.2476128897859895
    tremor: 0.0779239777297434
  label: down
- name: cylinder-down-47
  object:
    shape: cylinder
    mass: 0.04266010724605657
  grasp_force: 1.8673206770625677
  sensor_noise: 1.4745475316543024
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.857599258624417
    onset: 0.5
    duration: 2.0982584770546815
    rise: 0.688582136253747
    off_axis_deg: 14.083999683633426
    tremor: 0.0071368092406019915
  label: down
- name: cylinder-joint_grasp-0
  object:
    shape: cylinder
    mass: 0.06660429049427369
  grasp_force: 2.233133683954967
  sensor_noise: 1.171456661034918
  perturbations:
  - kind: hold
    magnitude: 0.4457342806475212
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.036642277891843364
  label: joint_grasp
- name: cylinder-joint_grasp-1
  object:
    shape: cylinder
    mass: 0.09237827313625102
  grasp_force: 2.118723453230595
  sensor_noise: 0.5390123830292868
  perturbations:
  - kind: hold
    magnitude: 0.14201841635537105
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07898217344784941
  label: joint_grasp
- name: cylinder-joint_grasp-2
  object:
    shape: cylinder
    mass: 0.09032591704564755
  grasp_force: 1.922446890951555
  sensor_noise: 0.8996564798416615
  perturbations:
  - kind: hold
    magnitude: 0.4896205358815535
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08776409397564199
  label: joint_grasp
- name: cylinder-joint_grasp-3
  object:
    shape: cylinder
    mass: 0.09977809164667639
  grasp_force: 1.805343293367125
  sensor_noise: 1.2634814578426925
  perturbations:
  - kind: hold
    magnitude: 0.13888112119279322
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07433815854815586
  label: joint_grasp
- name: cylinder-joint_grasp-4
  object:
    shape: cylinder
    mass: 0.06436671138615319
  grasp_force: 1.7510003188146475
  sensor_noise: 0.728947587684023
  perturbations:
  - kind: hold
    magnitude: 0.46411974987259685
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09015122843575811
  label: joint_grasp
- name: cylinder-joint_grasp-5
  object:
    shape: cylinder
    mass: 0.09730915136956694
  grasp_force: 2.237932157070107
  sensor_noise: 1.3027319544883187
  perturbations:
  - kind: hold
    magnitude: 0.3061822932633692
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06696822985791011
  label: joint_grasp
- name: cylinder-joint_grasp-6
  object:
    shape: cylinder
    mass: 0.08600942586618024
  grasp_force: 1.8186311446160046
  sensor_noise: 1.167672728352172
  perturbations:
  - kind: hold
    magnitude: 0.25903736825719925
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08317223567120682
  label: joint_grasp
- name: cylinder-joint_grasp-7
  object:
    shape: cylinder
    mass: 0.04275990141133529
  grasp_force: 2.0841216284021495
  sensor_noise: 0.6330605954166431
  perturbations:
  - kind: hold
    magnitude: 0.3168599314567171
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03779579066240757
  label: joint_grasp
- name: cylinder-joint_grasp-8
  object:
    shape: cylinder
    mass: 0.09865463005257108
  grasp_force: 1.7802662343848359
  sensor_noise: 0.982311084815713
  perturbations:
  - kind: hold
    magnitude: 0.18418170283258034
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04074121982075691
  label: joint_grasp
- name: cylinder-joint_grasp-9
  object:
    shape: cylinder
    mass: 0.08079379688039412
  grasp_force: 1.741166089251318
  sensor_noise: 1.4306648360257754
  perturbations:
  - kind: hold
    magnitude: 0.30841307454601674
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.023833385593076937
  label: joint_grasp
- name: cylinder-joint_grasp-10
  object:
    shape: cylinder
    mass: 0.09686285231251736
  grasp_force: 1.9908865701197458
  sensor_noise: 0.582834178099156
  perturbations:
  - kind: hold
    magnitude: 0.31723977832752537
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.050794308276655376
  label: joint_grasp
- name: cylinder-joint_grasp-11
  object:
    shape: cylinder
    mass: 0.04631988058747384
  grasp_force: 2.1667767060593106
  sensor_noise: 1.8303533068096702
  perturbations:
  - kind: hold
    magnitude: 0.38010781986460895
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0566055826473995
  label: joint_grasp
- name: cylinder-joint_grasp-12
  object:
    shape: cylinder
    mass: 0.08967426295486874
  grasp_force: 1.7136864800987077
  sensor_noise: 0.8252478643719983
  perturbations:
  - kind: hold
    magnitude: 0.3334072310587681
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03535295704123479
  label: joint_grasp
- name: cylinder-joint_grasp-13
  object:
    shape: cylinder
    mass: 0.07959712949979682
  grasp_force: 1.9905554598407238
  sensor_noise: 1.7282901210645965
  perturbations:
  - kind: hold
    magnitude: 0.49318956774533473
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.024498400674666704
  label: joint_grasp
- name: cylinder-joint_grasp-14
  object:
    shape: cylinder
    mass: 0.08424663423677235
  grasp_force: 1.7363179767863601
  sensor_noise: 1.3049498622541424
  perturbations:
  - kind: hold
    magnitude: 0.24297241027782085
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.058222890788538484
  label: joint_grasp
- name: cylinder-joint_grasp-15
  object:
    shape: cylinder
    mass: 0.08457585556888822
  grasp_force: 1.7036428410720732
  sensor_noise: 1.4483559812644673
  perturbations:
  - kind: hold
    magnitude: 0.45107011951159415
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09111262088073584
  label: joint_grasp
- name: cylinder-joint_grasp-16
  object:
    shape: cylinder
    mass: 0.07053570772583324
  grasp_force: 2.0887285745804056
  sensor_noise: 0.7334484688140688
  perturbations:
  - kind: hold
    magnitude: 0.18273400152913719
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09824669033552327
  label: joint_grasp
- name: cylinder-joint_grasp-17
  object:
    shape: cylinder
    mass: 0.042141949241914556
  grasp_force: 2.245542937095244
  sensor_noise: 0.900856134080434
  perturbations:
  - kind: hold
    magnitude: 0.3123169800104989
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.038846351174671806
  label: joint_grasp
- name: cylinder-joint_grasp-18
  object:
    shape: cylinder
    mass: 0.04540600353487527
  grasp_force: 2.218521576823859
  sensor_noise: 1.4475712475854658
  perturbations:
  - kind: hold
    magnitude: 0.45066304614117403
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07050344735715439
  label: joint_grasp
- name: cylinder-joint_grasp-19
  object:
    shape: cylinder
    mass: 0.0831707906640747
  grasp_force: 1.770709663821268
  sensor_noise: 0.512136970140094
  perturbations:
  - kind: hold
    magnitude: 0.13491315468464188
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08806421129903876
  label: joint_grasp
- name: cylinder-joint_grasp-20
  object:
    shape: cylinder
    mass: 0.041984709043253084
  grasp_force: 1.7583966819977115
  sensor_noise: 0.65581241895852
  perturbations:
  - kind: hold
    magnitude: 0.12603935108171008
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.046507259607092746
  label: joint_grasp
- name: cylinder-joint_grasp-21
  object:
    shape: cylinder
    mass: 0.07586824029043732
  grasp_force: 2.2499495199679016
  sensor_noise: 0.7552337402208351
  perturbations:
  - kind: hold
    magnitude: 0.11978797402504116
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09717255316640237
  label: joint_grasp
- name: cylinder-joint_grasp-22
  object:
    shape: cylinder
    mass: 0.04838436853547412
  grasp_force: 2.1430140893061975
  sensor_noise: 1.8933093288956973
  perturbations:
  - kind: hold
    magnitude: 0.2640600486513972
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09885557016643352
  label: joint_grasp
- name: cylinder-joint_grasp-23
  object:
    shape: cylinder
    mass: 0.05876752670639977
  grasp_force: 1.798830781221665
  sensor_noise: 1.790713417127985
  perturbations:
  - kind: hold
    magnitude: 0.3627774783891823
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.044196171462502154
  label: joint_grasp
- name: cylinder-joint_grasp-24
  object:
    shape: cylinder
    mass: 0.04235373564408314
  grasp_force: 1.8785837159842778
  sensor_noise: 1.436611393513687
  perturbations:
  - kind: hold
    magnitude: 0.32815712020713816
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04192322077150091
  label: joint_grasp
- name: cylinder-joint_grasp-25
  object:
    shape: cylinder
    mass: 0.06502989404187123
  grasp_force: 1.9029844257252875
  sensor_noise: 0.6141478675291956
  perturbations:
  - kind: hold
    magnitude: 0.35654777636067825
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06322710615424915
  label: joint_grasp
- name: cylinder-joint_grasp-26
  object:
    shape: cylinder
    mass: 0.09209619636604055
  grasp_force: 2.1830885332325303
  sensor_noise: 1.1047760392832118
  perturbations:
  - kind: hold
    magnitude: 0.4068757666746765
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06987562690230091
  label: joint_grasp
- name: cylinder-joint_grasp-27
  object:
    shape: cylinder
    mass: 0.09496152221189734
  grasp_force: 1.8356317788538954
  sensor_noise: 0.9522703341064003
  perturbations:
  - kind: hold
    magnitude: 0.2925869987362171
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.030894481549571175
  label: joint_grasp
- name: cylinder-joint_grasp-28
  object:
    shape: cylinder
    mass: 0.07471814892596013
  grasp_force: 1.9367436830951459
  sensor_noise: 1.60854131602735
  perturbations:
  - kind: hold
    magnitude: 0.4219984641094059
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.027795274976586005
  label: joint_grasp
- name: cylinder-joint_grasp-29
  object:
    shape: cylinder
    mass: 0.09974964848499418
  grasp_force: 2.16983564742117
  sensor_noise: 1.6329383114294025
  perturbations:
  - kind: hold
    magnitude: 0.19747863982622593
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04042506222576384
  label: joint_grasp
- name: cylinder-joint_grasp-30
  object:
    shape: cylinder
    mass: 0.0926841787686909
  grasp_force: 1.7284635308839122
  sensor_noise: 0.6819505812444426
  perturbations:
  - kind: hold
    magnitude: 0.34169095233915936
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.038928383396043736
  label: joint_grasp
- name: cylinder-joint_grasp-31
  object:
    shape: cylinder
    mass: 0.07116890688606713
  grasp_force: 2.0182181030803505
  sensor_noise: 1.1013856017587738
  perturbations:
  - kind: hold
    magnitude: 0.41984845251077574
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03619515023920404
  label: joint_grasp
- name: cylinder-joint_grasp-32
  object:
    shape: cylinder
    mass: 0.08529964357942257
  grasp_force: 1.9485627233110223
  sensor_noise: 1.8556807442158636
  perturbations:
  - kind: hold
    magnitude: 0.16180042763505745
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03826460587823162
  label: joint_grasp
- name: cylinder-joint_grasp-33
  object:
    shape: cylinder
    mass: 0.059706106833650296
  grasp_force: 1.8249268535064018
  sensor_noise: 0.9579420086209915
  perturbations:
  - kind: hold
    magnitude: 0.253596480518356
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08218162267665105
  label: joint_grasp
- name: cylinder-joint_grasp-34
  object:
    shape: cylinder
    mass: 0.08165138193405326
  grasp_force: 2.1698781639750377
  sensor_noise: 1.3249388665652932
  perturbations:
  - kind: hold
    magnitude: 0.21635169945565821
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03151354114979921
  label: joint_grasp
- name: cylinder-joint_grasp-35
  object:
    shape: cylinder
    mass: 0.09709988218814561
  grasp_force: 2.0758766749992383
  sensor_noise: 0.8141308345798275
  perturbations:
  - kind: hold
    magnitude: 0.2228086410224448
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06568862592218984
  label: joint_grasp
- name: cylinder-joint_grasp-36
  object:
    shape: cylinder
    mass: 0.06785292004045931
  grasp_force: 1.726638962997042
  sensor_noise: 0.9630690759034826
  perturbations:
  - kind: hold
    magnitude: 0.32804040857878963
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08491175068520943
  label: joint_grasp
- name: cylinder-joint_grasp-37
  object:
    shape: cylinder
    mass: 0.051542562558099095
  grasp_force: 1.8417752206120637
  sensor_noise: 1.1317658819167495
  perturbations:
  - kind: hold
    magnitude: 0.21639934716615136
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08651767734197767
  label: joint_grasp
- name: cylinder-joint_grasp-38
  object:
    shape: cylinder
    mass: 0.0732089706767331
  grasp_force: 1.8305489802739616
  sensor_noise: 1.236013650167583
  perturbations:
  - kind: hold
    magnitude: 0.3079600979654129
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04137149981552367
  label: joint_grasp
- name: cylinder-joint_grasp-39
  object:
    shape: cylinder
    mass: 0.07587691957654144
  grasp_force: 2.1631237414480435
  sensor_noise: 0.8247417658192533
  perturbations:
  - kind: hold
    magnitude: 0.21997739977218345
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03226806631196246
  label: joint_grasp
- name: cylinder-joint_grasp-40
  object:
    shape: cylinder
    mass: 0.05917220609721684
  grasp_force: 2.1692510221811676
  sensor_noise: 1.6172929398905813
  perturbations:
  - kind: hold
    magnitude: 0.4699587146564622
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.051103020584031385
  label: joint_grasp
- name: cylinder-joint_grasp-41
  object:
    shape: cylinder
    mass: 0.045914225006293816
  grasp_force: 1.800526860009536
  sensor_noise: 1.2706239447169838
  perturbations:
  - kind: hold
    magnitude: 0.14423053225918345
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07611899145273654
  label: joint_grasp
- name: cylinder-joint_grasp-42
  object:
    shape: cylinder
    mass: 0.058096113841692595
  grasp_force: 1.9856906920114112
  sensor_noise: 1.1190162309695308
  perturbations:
  - kind: hold
    magnitude: 0.24937680658466133
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08711439573675755
  label: joint_grasp
- name: cylinder-joint_grasp-43
  object:
    shape: cylinder
    mass: 0.04235727692854108
  grasp_force: 2.226657942447447
  sensor_noise: 0.6374068570490408
  perturbations:
  - kind: hold
    magnitude: 0.14959691863226895
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03563397771153119
  label: joint_grasp
- name: cylinder-joint_grasp-44
  object:
    shape: cylinder
    mass: 0.09156571674135458
  grasp_force: 2.287049688894147
  sensor_noise: 0.739136197945091
  perturbations:
  - kind: hold
    magnitude: 0.3184579778269525
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0675435713438047
  label: joint_grasp
- name: cylinder-joint_grasp-45
  object:
    shape: cylinder
    mass: 0.05171222430815271
  grasp_force: 2.1355544383308316
  sensor_noise: 1.1896392008702164
  perturbations:
  - kind: hold
    magnitude: 0.1972271709917658
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03950038718818199
  label: joint_grasp
- name: cylinder-joint_grasp-46
  object:
    shape: cylinder
    mass: 0.0775038442802462
  grasp_force: 1.7209429645322465
  sensor_noise: 1.7206191685691752
  perturbations:
  - kind: hold
    magnitude: 0.42088330966376175
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06369916451421498
  label: joint_grasp
- name: cylinder-joint_grasp-47
  object:
    shape: cylinder
    mass: 0.04154326064046481
  grasp_force: 2.11785045957019
  sensor_noise: 1.0641171788351822
  perturbations:
  - kind: hold
    magnitude: 0.1273135184287414
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04497819864213133
  label: joint_grasp
- name: cylinder-twist-0
  object:
    shape: cylinder
    mass: 0.06366939740258305
  grasp_force: 1.773597033905605
  sensor_noise: 1.9212811442303686
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.027926378510865282
    onset: 0.5
    duration: 1.3530307809941422
    rise: 0.52401130721118
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-1
  object:
    shape: cylinder
    mass: 0.07075854561520233
  grasp_force: 2.003666993547536
  sensor_noise: 1.0683447555395007
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.035088335581044516
    onset: 0.5
    duration: 1.1469799076232499
    rise: 0.24516560364509613
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-2
  object:
    shape: cylinder
    mass: 0.07028140224519866
  grasp_force: 1.9703050459064926
  sensor_noise: 1.1296337561411711
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.03217191213245245
    onset: 0.5
    duration: 1.197627281897195
    rise: 0.569351106514254
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-3
  object:
    shape: cylinder
    mass: 0.06309673053968862
  grasp_force: 2.1122241797920007
  sensor_noise: 1.3277685838488669
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.01856732146317843
    onset: 0.5
    duration: 1.6409467564970301
    rise: 0.5247026562820276
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-4
  object:
    shape: cylinder
    mass: 0.058310898447450146
  grasp_force: 1.9776845239306866
  sensor_noise: 0.8855391140340241
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.03391456372237241
    onset: 0.5
    duration: 1.277355486573509
    rise: 0.26191633929873326
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-5
  object:
    shape: cylinder
    mass: 0.05148937314071621
  grasp_force: 2.155827644281617
  sensor_noise: 0.6131880447472515
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.03445601678902138
    onset: 0.5
    duration: 1.127009023976174
    rise: 0.37217739561635155
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-6
  object:
    shape: cylinder
    mass: 0.07641943160099068
  grasp_force: 1.9957836684691226
  sensor_noise: 0.5013802059882595
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.011575401851524296
    onset: 0.5
    duration: 1.3014626994722374
    rise: 0.5982954377496935
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-7
  object:
    shape: cylinder
    mass: 0.04107354115857209
  grasp_force: 2.018892260203031
  sensor_noise: 0.8996938856581694
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.012804176104456992
    onset: 0.5
    duration: 0.8662798798084842
    rise: 0.21895718009705525
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-8
  object:
    shape: cylinder
    mass: 0.08028441078026162
  grasp_force: 1.774902085762149
  sensor_noise: 1.9374793377810773
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.03712446702950311
    onset: 0.5
    duration: 1.3922969980631739
    rise: 0.3223270057429263
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-9
  object:
    shape: cylinder
    mass: 0.06081596452499471
  grasp_force: 2.0515121134790877
  sensor_noise: 1.4446730727769455
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.03892895032863451
    onset: 0.5
    duration: 1.6136527875125795
    rise: 0.5746855390659007
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-10
  object:
    shape: cylinder
    mass: 0.04943389380082292
  grasp_force: 2.057203981237704
  sensor_noise: 0.6213244478300194
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.034619087799484145
    onset: 0.5
    duration: 1.3199842104524526
    rise: 0.5034325264751462
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-11
  object:
    shape: cylinder
    mass: 0.05699263273708839
  grasp_force: 2.1345184630170504
  sensor_noise: 1.8648301652314734
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.030612903599292945
    onset: 0.5
    duration: 1.3514840147747804
    rise: 0.5312195833415905
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-12
  object:
    shape: cylinder
    mass: 0.05913826900195443
  grasp_force: 2.1500396527172594
  sensor_noise: 1.4867030618332984
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.03933800207609262
    onset: 0.5
    duration: 1.1794282324657548
    rise: 0.40324210439880703
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-13
  object:
    shape: cylinder
    mass: 0.09776551250297327
  grasp_force: 2.185676672940615
  sensor_noise: 1.3275134113740465
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.024670909939391174
    onset: 0.5
    duration: 1.4364512559030422
    rise: 0.2644744928002186
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-14
  object:
    shape: cylinder
    mass: 0.04001878674846098
  grasp_force: 1.9109630563423077
  sensor_noise: 1.0210037025308232
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.01744089105303975
    onset: 0.5
    duration: 1.3638985188097723
    rise: 0.21923926876295408
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-15
  object:
    shape: cylinder
    mass: 0.0857489737383649
  grasp_force: 1.8688697671382062
  sensor_noise: 1.669476076035483
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.039198773616098456
    onset: 0.5
    duration: 1.7577430018397875
    rise: 0.5693012080798203
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-16
  object:
    shape: cylinder
    mass: 0.07230909023835563
  grasp_force: 1.7657630444179917
  sensor_noise: 1.283289943389564
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.012308982833250054
    onset: 0.5
    duration: 1.4387493089415204
    rise: 0.4164880924806783
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-17
  object:
    shape: cylinder
    mass: 0.04369963434153292
  grasp_force: 1.8679458105315667
  sensor_noise: 1.7859012602698514
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.016208122941693312
    onset: 0.5
    duration: 1.0614323546205826
    rise: 0.24186580434378127
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-18
  object:
    shape: cylinder
    mass: 0.06078360104777158
  grasp_force: 2.1878101404149493
  sensor_noise: 0.6168161315066809
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.03365890528428768
    onset: 0.5
    duration: 1.6732155498093826
    rise: 0.5246530610953297
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-19
  object:
    shape: cylinder
    mass: 0.04157240318631892
  grasp_force: 2.2953258405195025
  sensor_noise: 1.105931978015364
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.039690693111826526
    onset: 0.5
    duration: 1.4238546908716847
    rise: 0.5619515440790116
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-20
  object:
    shape: cylinder
    mass: 0.0708847870887414
  grasp_force: 1.9809804922740193
  sensor_noise: 1.9974740844894776
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.022870345224048683
    onset: 0.5
    duration: 1.5010630049214717
    rise: 0.46785957775411746
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-21
  object:
    shape: cylinder
    mass: 0.08195275760116386
  grasp_force: 2.136492795238474
  sensor_noise: 1.3603814185387895
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.01946582859584125
    onset: 0.5
    duration: 1.3125368997561204
    rise: 0.3866498200980232
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-22
  object:
    shape: cylinder
    mass: 0.07284720920913718
  grasp_force: 2.0656590121195344
  sensor_noise: 0.5823975581848657
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.03233132158618869
    onset: 0.5
    duration: 1.1717505882859673
    rise: 0.4957016155442625
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-23
  object:
    shape: cylinder
    mass: 0.08590386817921401
  grasp_force: 2.2699739925897573
  sensor_noise: 1.9233308865079515
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.014353504933524816
    onset: 0.5
    duration: 1.4925265487901398
    rise: 0.4245547566125105
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-24
  object:
    shape: cylinder
    mass: 0.0709837490326382
  grasp_force: 2.242939276025449
  sensor_noise: 1.3082526445530118
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.010717379046799026
    onset: 0.5
    duration: 1.3826823625982998
    rise: 0.2470981421553009
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-25
  object:
    shape: cylinder
    mass: 0.09532531924181879
  grasp_force: 1.7565359817836228
  sensor_noise: 1.522711540470382
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.03621429534620872
    onset: 0.5
    duration: 1.4977570610723225
    rise: 0.31806199289610704
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-26
  object:
    shape: cylinder
    mass: 0.0670343367741672
  grasp_force: 1.930452913082287
  sensor_noise: 1.850929139979895
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.03867679490677505
    onset: 0.5
    duration: 1.2900422158442273
    rise: 0.5572115229844695
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-27
  object:
    shape: cylinder
    mass: 0.06379477575514494
  grasp_force: 2.1557313113139416
  sensor_noise: 0.8647414067051074
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.0228373952095225
    onset: 0.5
    duration: 1.6578817145639577
    rise: 0.47663261666777373
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-28
  object:
    shape: cylinder
    mass: 0.09155298077889051
  grasp_force: 2.2675421502684596
  sensor_noise: 1.3720734348074295
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.031229586071127163
    onset: 0.5
    duration: 0.9742310912689349
    rise: 0.302113279584331
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-29
  object:
    shape: cylinder
    mass: 0.057546662136169296
  grasp_force: 2.1044059321495805
  sensor_noise: 1.8082449426298774
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.018051927472115335
    onset: 0.5
    duration: 0.9292131215571651
    rise: 0.2728002576392456
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-30
  object:
    shape: cylinder
    mass: 0.04097247888850941
  grasp_force: 1.8650193558115769
  sensor_noise: 1.1763958800026377
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.030513749177539837
    onset: 0.5
    duration: 1.3755619884201353
    rise: 0.25771376897205656
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-31
  object:
    shape: cylinder
    mass: 0.042455662721565084
  grasp_force: 2.1571602890306742
  sensor_noise: 0.961075007136728
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.03871136886624391
    onset: 0.5
    duration: 1.178930245710948
    rise: 0.36548860348823875
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-32
  object:
    shape: cylinder
    mass: 0.051817000698701196
  grasp_force: 2.198729207822521
  sensor_noise: 0.826650404164764
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.01480469813472111
    onset: 0.5
    duration: 1.517778627603378
    rise: 0.4421578805719666
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-33
  object:
    shape: cylinder
    mass: 0.07855973288770937
  grasp_force: 1.7570436860377374
  sensor_noise: 1.6095531073154608
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.020307240663993382
    onset: 0.5
    duration: 1.394671584079907
    rise: 0.3476983801957167
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-34
  object:
    shape: cylinder
    mass: 0.04232435618547107
  grasp_force: 2.166030629144573
  sensor_noise: 1.3713938821447784
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.03581834079751399
    onset: 0.5
    duration: 1.6211859186118258
    rise: 0.5076453238386909
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-35
  object:
    shape: cylinder
    mass: 0.056967034927737845
  grasp_force: 2.0336575528255043
  sensor_noise: 1.292969838712724
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.03456874851047459
    onset: 0.5
    duration: 1.313437008827889
    rise: 0.4910750748678493
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-36
  object:
    shape: cylinder
    mass: 0.07315049694347481
  grasp_force: 2.066152670037257
  sensor_noise: 0.7106585866882784
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.013873071915838368
    onset: 0.5
    duration: 1.1736805783879878
    rise: 0.4275438952925884
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-37
  object:
    shape: cylinder
    mass: 0.041991193938197606
  grasp_force: 1.8777443412767658
  sensor_noise: 0.7277743826231414
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.0327739090520721
    onset: 0.5
    duration: 1.288295945640781
    rise: 0.5260080562813461
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-38
  object:
    shape: cylinder
    mass: 0.07344650716865687
  grasp_force: 1.8587501044213361
  sensor_noise: 0.5305635227486991
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.027611298697361633
    onset: 0.5
    duration: 1.4051456910681888
    rise: 0.46836494123427647
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-39
  object:
    shape: cylinder
    mass: 0.06555236682781479
  grasp_force: 2.1708431569891324
  sensor_noise: 1.9334783372442639
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.013432161117172861
    onset: 0.5
    duration: 1.257695420263089
    rise: 0.2317326597916631
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-40
  object:
    shape: cylinder
    mass: 0.0865164423029833
  grasp_force: 1.9959690866146798
  sensor_noise: 0.7002788385178097
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.02966237749170527
    onset: 0.5
    duration: 1.2056491258650337
    rise: 0.38779209450370644
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-41
  object:
    shape: cylinder
    mass: 0.07048378213094769
  grasp_force: 2.1437380455580834
  sensor_noise: 1.533213359415862
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.016179092869575206
    onset: 0.5
    duration: 1.2483450673382326
    rise: 0.30384773236167745
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-42
  object:
    shape: cylinder
    mass: 0.09123295450092861
  grasp_force: 2.2802412707181645
  sensor_noise: 0.6800800257028735
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.017911536915416505
    onset: 0.5
    duration: 1.2232703531391769
    rise: 0.3045243992622958
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-43
  object:
    shape: cylinder
    mass: 0.09595875808306889
  grasp_force: 1.8748980339171093
  sensor_noise: 0.6847397745492929
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.019294098973553015
    onset: 0.5
    duration: 1.462804576094848
    rise: 0.3282618085425518
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-44
  object:
    shape: cylinder
    mass: 0.07991507738189216
  grasp_force: 2.1345445035136486
  sensor_noise: 1.1512422839195156
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.011175178276035837
    onset: 0.5
    duration: 1.604203614579455
    rise: 0.4983663430766949
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-45
  object:
    shape: cylinder
    mass: 0.08327421093494178
  grasp_force: 1.725986477799029
  sensor_noise: 1.5453268104075164
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.012242414542601528
    onset: 0.5
    duration: 1.3687343576344315
    rise: 0.3444422946663191
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-46
  object:
    shape: cylinder
    mass: 0.08167774636673762
  grasp_force: 2.073788999696415
  sensor_noise: 0.9691116607596857
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.022172220580202212
    onset: 0.5
    duration: 1.0522051773701835
    rise: 0.28160154336365034
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-twist-47
  object:
    shape: cylinder
    mass: 0.06322240960495239
  grasp_force: 1.8881354741564746
  sensor_noise: 1.8868552396805807
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.0362138602997916
    onset: 0.5
    duration: 1.0628041462535807
    rise: 0.39903816028327876
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: cylinder-bump-0
  object:
    shape: cylinder
    mass: 0.08768044773676159
  grasp_force: 2.1683179732928757
  sensor_noise: 1.4672185353486549
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 9.317369403782948
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-1
  object:
    shape: cylinder
    mass: 0.08223377579262747
  grasp_force: 1.975819358062721
  sensor_noise: 1.8430055085883879
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 9.964998692471353
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-2
  object:
    shape: cylinder
    mass: 0.08009185310043741
  grasp_force: 1.902573515991664
  sensor_noise: 0.6930844001325059
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 9.558176499864373
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-3
  object:
    shape: cylinder
    mass: 0.07407118434112986
  grasp_force: 1.894716413445575
  sensor_noise: 1.7481633166187636
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 5.937555580795534
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-4
  object:
    shape: cylinder
    mass: 0.08180536115488621
  grasp_force: 2.2959195520329523
  sensor_noise: 1.4976615081667115
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 4.9859374654377095
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-5
  object:
    shape: cylinder
    mass: 0.09105810744477075
  grasp_force: 1.9219685218655262
  sensor_noise: 1.5590010189400731
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 3.42795008177547
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-6
  object:
    shape: cylinder
    mass: 0.06566279861562271
  grasp_force: 2.1343989894624604
  sensor_noise: 0.8472157782777301
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 7.087403592932516
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-7
  object:
    shape: cylinder
    mass: 0.08053749684369127
  grasp_force: 2.038661671689008
  sensor_noise: 1.1700658426469763
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 5.257964381036826
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-8
  object:
    shape: cylinder
    mass: 0.0725903289588277
  grasp_force: 1.7625897110424864
  sensor_noise: 0.9070481543888059
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 3.823990869164653
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-9
  object:
    shape: cylinder
    mass: 0.06920942148059746
  grasp_force: 2.2329895001435855
  sensor_noise: 1.7084780741982164
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 4.793752560156677
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-10
  object:
    shape: cylinder
    mass: 0.06586495455852084
  grasp_force: 1.8869905880268756
  sensor_noise: 0.8601837214401977
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 9.267760417468788
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-11
  object:
    shape: cylinder
    mass: 0.09044556459710884
  grasp_force: 2.033484403046224
  sensor_noise: 1.3467489672534771
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 6.190181255544657
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-12
  object:
    shape: cylinder
    mass: 0.08190539256100025
  grasp_force: 2.181393995843522
  sensor_noise: 1.1663047359538252
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 9.676375759395373
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-13
  object:
    shape: cylinder
    mass: 0.08046682784075931
  grasp_force: 2.154145221197221
  sensor_noise: 0.633666441617365
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 4.758647411383524
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-14
  object:
    shape: cylinder
    mass: 0.05943406434346541
  grasp_force: 1.9262994166646148
  sensor_noise: 1.6351920951275398
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 4.712149457298317
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-15
  object:
    shape: cylinder
    mass: 0.06856536941295191
  grasp_force: 2.199846028996576
  sensor_noise: 1.1836574419674877
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 8.478195475345842
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-16
  object:
    shape: cylinder
    mass: 0.06008621867887372
  grasp_force: 1.9421409818414506
  sensor_noise: 1.2195497565503473
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 5.349560669372847
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-17
  object:
    shape: cylinder
    mass: 0.060086944587668105
  grasp_force: 2.046856506125547
  sensor_noise: 0.7055578909381196
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 8.348646388467984
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-18
  object:
    shape: cylinder
    mass: 0.08516572231195235
  grasp_force: 2.109819485062037
  sensor_noise: 0.9592767179401342
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 5.386671189678406
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-19
  object:
    shape: cylinder
    mass: 0.060091747082009685
  grasp_force: 1.803779902835062
  sensor_noise: 0.5674168976100674
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 7.542714629167995
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-20
  object:
    shape: cylinder
    mass: 0.06828198822338527
  grasp_force: 1.8380863169031803
  sensor_noise: 1.0588561466389377
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 4.807054899585728
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-21
  object:
    shape: cylinder
    mass: 0.055093876563491385
  grasp_force: 1.7485062902784834
  sensor_noise: 0.7874656900451054
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 3.0610855329776396
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-22
  object:
    shape: cylinder
    mass: 0.06217537709560631
  grasp_force: 1.7997850086160128
  sensor_noise: 1.253982560602603
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 6.343085159441941
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-23
  object:
    shape: cylinder
    mass: 0.06420980765190129
  grasp_force: 2.24522715115943
  sensor_noise: 1.3463785093785208
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 6.890173437862394
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-24
  object:
    shape: cylinder
    mass: 0.055582211938421465
  grasp_force: 2.2197439305230446
  sensor_noise: 1.9939920315812203
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 5.364237767180192
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-25
  object:
    shape: cylinder
    mass: 0.09106265661806227
  grasp_force: 1.8041114812749426
  sensor_noise: 1.599672278659339
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 8.078728534866823
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-26
  object:
    shape: cylinder
    mass: 0.07837343884316063
  grasp_force: 1.9010271919840938
  sensor_noise: 1.4820248549173631
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 8.078972224255278
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-27
  object:
    shape: cylinder
    mass: 0.06404153321467843
  grasp_force: 2.079935452932964
  sensor_noise: 0.5265503744352525
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 3.474320033191079
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-28
  object:
    shape: cylinder
    mass: 0.051728844868980384
  grasp_force: 1.7428180515073328
  sensor_noise: 1.2176537509607346
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 3.077894079346424
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-29
  object:
    shape: cylinder
    mass: 0.07397648227557665
  grasp_force: 2.178875099485773
  sensor_noise: 1.231959782564402
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 7.977621021114305
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-30
  object:
    shape: cylinder
    mass: 0.09134116755088764
  grasp_force: 1.9492523387895198
  sensor_noise: 0.6037526231025099
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 3.1915924359586936
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-31
  object:
    shape: cylinder
    mass: 0.05604286791169513
  grasp_force: 2.2041512682641313
  sensor_noise: 1.4467689209132413
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 8.427806115895779
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-32
  object:
    shape: cylinder
    mass: 0.0877811827643253
  grasp_force: 2.0972953418006433
  sensor_noise: 0.9527627493232711
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 5.209189984556023
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-33
  object:
    shape: cylinder
    mass: 0.05165481411308627
  grasp_force: 2.1240377876371026
  sensor_noise: 0.6886862838052261
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 8.118932598580741
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-34
  object:
    shape: cylinder
    mass: 0.07813220045461952
  grasp_force: 2.2305223075104537
  sensor_noise: 1.0811639728420739
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 8.61740609582679
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-35
  object:
    shape: cylinder
    mass: 0.06965753735640862
  grasp_force: 2.1095659404718443
  sensor_noise: 1.058846249528532
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 3.1908717569867515
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-36
  object:
    shape: cylinder
    mass: 0.07511463130060772
  grasp_force: 1.881764965014208
  sensor_noise: 1.6524170785052452
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 3.7978304566294074
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-37
  object:
    shape: cylinder
    mass: 0.056319444750088696
  grasp_force: 1.9537825665208959
  sensor_noise: 1.6103608806266025
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 9.365901042098677
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-38
  object:
    shape: cylinder
    mass: 0.06720622350683357
  grasp_force: 2.193749675748085
  sensor_noise: 1.4845327962471844
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 3.981403120911433
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-39
  object:
    shape: cylinder
    mass: 0.05684463538893865
  grasp_force: 2.2373960730607294
  sensor_noise: 0.5078155391244159
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 3.0170689285750445
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-40
  object:
    shape: cylinder
    mass: 0.09123763395788251
  grasp_force: 2.155249201472227
  sensor_noise: 1.7730552061921072
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 8.645428149252567
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-41
  object:
    shape: cylinder
    mass: 0.045762403892194485
  grasp_force: 2.0468626850754514
  sensor_noise: 1.0335927693332003
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 6.74666152783756
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-42
  object:
    shape: cylinder
    mass: 0.058828511470950376
  grasp_force: 1.830094474904837
  sensor_noise: 0.7748220134376338
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 5.654229546086322
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-43
  object:
    shape: cylinder
    mass: 0.08980840805264706
  grasp_force: 2.045387737430439
  sensor_noise: 0.9469610817381252
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 9.34850324189548
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-44
  object:
    shape: cylinder
    mass: 0.06197401016067834
  grasp_force: 1.9680840266922464
  sensor_noise: 1.6783708125260908
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 4.784123936460688
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-45
  object:
    shape: cylinder
    mass: 0.0641265370084807
  grasp_force: 2.029203517808821
  sensor_noise: 1.870895009861377
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 8.29548933720703
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-46
  object:
    shape: cylinder
    mass: 0.09377304345711156
  grasp_force: 2.005967979873801
  sensor_noise: 1.2103879398625406
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 4.17689130570052
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-bump-47
  object:
    shape: cylinder
    mass: 0.08929231337790358
  grasp_force: 1.758217697975981
  sensor_noise: 0.9346741201521045
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 4.561286801611221
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: cylinder-sequence-front-up
  object:
    shape: cylinder
    mass: 0.0831222976425193
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.4147320778311934
    onset: 0.5
    duration: 1.527608529093925
    rise: 0.5387273994655952
    off_axis_deg: 3.576249034918455
    tremor: 0.018860993206752115
  - kind: pull
    direction: up
    magnitude: 2.5566563282756705
    onset: 2.827608529093925
    duration: 1.7504631501922887
    rise: 0.40017305285671256
    off_axis_deg: 18.124440455682475
    tremor: 0.05232002408937853
  - kind: pull
    direction: back
    magnitude: 2.8544641140494895
    onset: 5.378071679286213
    duration: 1.3614108168848902
    rise: 0.2331712707199662
    off_axis_deg: 17.840340081720573
    tremor: 0.025677436240348798
  label: sequence
- name: cylinder-sequence-front-down
  object:
    shape: cylinder
    mass: 0.04250894495724737
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.048664616494864
    onset: 0.5
    duration: 1.8176313634539185
    rise: 0.6733313172047334
    off_axis_deg: 2.3979950233857505
    tremor: 0.004933706184672086
  - kind: pull
    direction: down
    magnitude: 3.2543867503451334
    onset: 3.117631363453919
    duration: 1.7701914109637644
    rise: 0.7832531486024823
    off_axis_deg: 16.070993191651574
    tremor: 0.004374540996576117
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.6878227744176835
    duration: 2.2559538092317424
    rise: 0.7660588454658446
    off_axis_deg: 5.879079603273927
    tremor: 0.07268086619413865
  label: sequence
- name: cylinder-sequence-front-twist
  object:
    shape: cylinder
    mass: 0.08443562795528019
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.152704864392979
    onset: 0.5
    duration: 1.287903151039772
    rise: 0.28726121351436307
    off_axis_deg: 15.089579726012335
    tremor: 0.012375904712831077
  - kind: torque
    axis: roll
    magnitude: 0.026823644230759676
    onset: 2.587903151039772
    duration: 1.119890362539759
    rise: 0.48469071204605446
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.022259140461875
    onset: 4.507793513579531
    duration: 1.5540296760420202
    rise: 0.3708801102818516
    off_axis_deg: 18.870101611474166
    tremor: 0.06172489778638792
  label: sequence
- name: cylinder-sequence-front-bump
  object:
    shape: cylinder
    mass: 0.06931673351306329
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.3398935337276634
    onset: 0.5
    duration: 1.732690157550278
    rise: 0.6861900054778268
    off_axis_deg: 16.248158612832448
    tremor: 0.02380512724120324
  - kind: impulse
    direction: back
    magnitude: 6.124996910970133
    onset: 3.0326901575502783
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.8526901575502785
    duration: 1.8618979400099605
    rise: 0.5734593048988907
    off_axis_deg: 7.900793659664062
    tremor: 0.07021222571183229
  label: sequence
- name: cylinder-sequence-up-front
  object:
    shape: cylinder
    mass: 0.09928505510728117
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.00718144497786
    onset: 0.5
    duration: 1.5034546384010543
    rise: 0.21853681641118994
    off_axis_deg: 18.989699694690913
    tremor: 0.06493092723828993
  - kind: pull
    direction: front
    magnitude: 4.127694158959276
    onset: 2.803454638401054
    duration: 1.4764781932477926
    rise: 0.5399137335932505
    off_axis_deg: 18.147224940324328
    tremor: 0.06122837390055574
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.079932831648846
    duration: 1.5867149387219526
    rise: 0.4967503523901123
    off_axis_deg: 7.070084969940968
    tremor: 0.05296425596341615
  label: sequence
- name: cylinder-sequence-up-down
  object:
    shape: cylinder
    mass: 0.08663283988903829
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.73372436657442
    onset: 0.5
    duration: 1.667108808989263
    rise: 0.38815918963367885
    off_axis_deg: 3.185631705870704
    tremor: 0.054105927500030813
  - kind: pull
    direction: down
    magnitude: 2.094045690916421
    onset: 2.9671088089892628
    duration: 1.4254775458944935
    rise: 0.532333196667542
    off_axis_deg: 3.291403922151026
    tremor: 0.0694355362779826
  - kind: pull
    direction: back
    magnitude: 3.2648160037486447
    onset: 5.192586354883756
    duration: 1.8003130628966044
    rise: 0.48465078441568044
    off_axis_deg: 4.171698054818316
    tremor: 0.019879946874194313
  label: sequence
- name: cylinder-sequence-up-twist
  object:
    shape: cylinder
    mass: 0.04939587213234736
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.6045301532590974
    onset: 0.5
    duration: 1.7510914598355118
    rise: 0.38529306851704986
    off_axis_deg: 6.077669017304467
    tremor: 0.009942095439760844
  - kind: torque
    axis: pitch
    magnitude: 0.01429482066126414
    onset: 3.0510914598355114
    duration: 1.0565751591003953
    rise: 0.3036669802636104
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.1716336510804277
    onset: 4.907666618935907
    duration: 1.4356242456917951
    rise: 0.5772283456878828
    off_axis_deg: 9.890956535285644
    tremor: 0.023343511973129765
  label: sequence
- name: cylinder-sequence-up-bump
  object:
    shape: cylinder
    mass: 0.09075894707376687
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.394481653097271
    onset: 0.5
    duration: 1.7085802717479315
    rise: 0.5046930374423504
    off_axis_deg: 15.021426613581209
    tremor: 0.03755949643045254
  - kind: impulse
    direction: down
    magnitude: 9.031758754698458
    onset: 3.008580271747931
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.9334181404962183
    onset: 3.8285802717479314
    duration: 1.087885791034881
    rise: 0.22497797277770804
    off_axis_deg: 2.1772366348131955
    tremor: 0.05097355676049936
  label: sequence
- name: cylinder-sequence-down-front
  object:
    shape: cylinder
    mass: 0.09992401419509989
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.0247644123063
    onset: 0.5
    duration: 1.691392036464466
    rise: 0.35472090041661275
    off_axis_deg: 3.700617705184621
    tremor: 0.03298356045780824
  - kind: pull
    direction: front
    magnitude: 4.149579587500625
    onset: 2.9913920364644655
    duration: 1.757146883971067
    rise: 0.5557452373374528
    off_axis_deg: 2.922289313285087
    tremor: 0.06643745194950675
  - kind: pull
    direction: back
    magnitude: 3.8917005392379154
    onset: 5.548538920435532
    duration: 1.9997591061927042
    rise: 0.686660927440901
    off_axis_deg: 9.115130056716065
    tremor: 0.05201892758719337
  label: sequence
- name: cylinder-sequence-down-up
  object:
    shape: cylinder
    mass: 0.06005798623534289
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.745793614336789
    onset: 0.5
    duration: 2.0311082802833065
    rise: 0.7849208698812855
    off_axis_deg: 17.35074238019128
    tremor: 0.004810509008425612
  - kind: pull
    direction: up
    magnitude: 1.461968276127378
    onset: 3.3311082802833063
    duration: 1.4734599627058054
    rise: 0.5449641436787762
    off_axis_deg: 7.1839250116485935
    tremor: 0.04453353751935386
  - kind: pull
    direction: back
    magnitude: 3.0159423390737805
    onset: 5.604568242989111
    duration: 1.9949591966112623
    rise: 0.524876977498157
    off_axis_deg: 10.18682185887642
    tremor: 0.058647691001095854
  label: sequence
- name: cylinder-sequence-down-twist
  object:
    shape: cylinder
    mass: 0.04523296957577374
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.9915624935760046
    onset: 0.5
    duration: 1.915295964820813
    rise: 0.646600203124821
    off_axis_deg: 15.085914979975392
    tremor: 0.04578853567070548
  - kind: torque
    axis: -yaw
    magnitude: 0.012891693216973678
    onset: 3.215295964820813
    duration: 1.4020270463123148
    rise: 0.5330135738986292
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.802156157166828
    onset: 5.417323011133127
    duration: 1.3768270760346368
    rise: 0.27240323863930993
    off_axis_deg: 4.401566362015668
    tremor: 0.06701028333780544
  label: sequence
- name: cylinder-sequence-down-bump
  object:
    shape: cylinder
    mass: 0.08479882822430115
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.7153197469981474
    onset: 0.5
    duration: 1.4476484952097102
    rise: 0.29245216918753314
    off_axis_deg: 5.345893325431619
    tremor: 0.046102381540974305
  - kind: impulse
    direction: right
    magnitude: 4.451685716680721
    onset: 2.7476484952097104
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.444242456563579
    onset: 3.5676484952097107
    duration: 1.8035938748915334
    rise: 0.38554136653840865
    off_axis_deg: 14.063565455478212
    tremor: 0.05145822273137839
  label: sequence
- name: cylinder-sequence-twist-front
  object:
    shape: cylinder
    mass: 0.081814230402255
  sensor_noise: 1.0
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.028337805400238017
    onset: 0.5
    duration: 1.3469279893885127
    rise: 0.5923912240815492
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 1.4470223411835685
    onset: 2.6469279893885127
    duration: 1.160535554840266
    rise: 0.2215791487099127
    off_axis_deg: 14.687452780203486
    tremor: 0.06516169315780916
  - kind: pull
    direction: back
    magnitude: 3.5716409407102767
    onset: 4.607463544228779
    duration: 1.763365600012123
    rise: 0.7552717070292654
    off_axis_deg: 16.77738178686977
    tremor: 0.07627761359070409
  label: sequence
- name: cylinder-sequence-twist-up
  object:
    shape: cylinder
    mass: 0.04969907126511263
  sensor_noise: 1.0
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.02232945930345908
    onset: 0.5
    duration: 0.9783093938733016
    rise: 0.22894321598832273
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 4.244493564504285
    onset: 2.2783093938733017
    duration: 1.6125052856227318
    rise: 0.7635563071315827
    off_axis_deg: 12.188638606437223
    tremor: 0.07881180664937423
  - kind: pull
    direction: back
    magnitude: 4.557765377066727
    onset: 4.690814679496033
    duration: 1.8829151502607133
    rise: 0.5142836762118802
    off_axis_deg: 9.430747977319998
    tremor: 0.03536067171137718
  label: sequence
- name: cylinder-sequence-twist-down
  object:
    shape: cylinder
    mass: 0.09732754702096102
  sensor_noise: 1.0
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.03537122751555333
    onset: 0.5
    duration: 1.238588632979126
    rise: 0.2765466702631932
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 2.641416870100499
    onset: 2.538588632979126
    duration: 2.052941887424054
    rise: 0.7617453628090811
    off_axis_deg: 16.66300372058577
    tremor: 0.001030182428482025
  - kind: pull
    direction: back
    magnitude: 2.744919167013158
    onset: 5.39153052040318
    duration: 1.8437347769412624
    rise: 0.3937123661240553
    off_axis_deg: 17.40977713586948
    tremor: 0.006760659419902568
  label: sequence
- name: cylinder-sequence-twist-bump
  object:
    shape: cylinder
    mass: 0.09526246788465054
  sensor_noise: 1.0
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.012158007222262523
    onset: 0.5
    duration: 1.4648348728638498
    rise: 0.45076152356726373
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: impulse
    direction: front
    magnitude: 4.811986982444697
    onset: 2.76483487286385
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.1107707598776138
    onset: 3.5848348728638504
    duration: 1.6853521126289026
    rise: 0.3935969343414928
    off_axis_deg: 14.365583419520378
    tremor: 0.06194793845131727
  label: sequence
- name: cylinder-sequence-bump-front
  object:
    shape: cylinder
    mass: 0.0751457163613216
  sensor_noise: 1.0
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 4.272797740122739
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 3.5828119572531767
    onset: 1.32
    duration: 1.6087835166751978
    rise: 0.6249487590532754
    off_axis_deg: 19.506169630518595
    tremor: 0.03815681801348785
  - kind: pull
    direction: back
    magnitude: 4.887095172414649
    onset: 3.7287835166751977
    duration: 2.1993301525023723
    rise: 0.769296485415331
    off_axis_deg: 9.189707199601864
    tremor: 0.02238214321180176
  label: sequence
- name: cylinder-sequence-bump-up
  object:
    shape: cylinder
    mass: 0.07369028645558398
  sensor_noise: 1.0
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 6.277411072912004
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 4.369012301609134
    onset: 1.32
    duration: 1.6579556714872545
    rise: 0.3464488062211575
    off_axis_deg: 17.306191957597466
    tremor: 0.04252310607348222
  - kind: pull
    direction: back
    magnitude: 4.449235758102592
    onset: 3.7779556714872546
    duration: 1.1040740801106788
    rise: 0.25559823898465006
    off_axis_deg: 3.090320189600666
    tremor: 0.07552961040199883
  label: sequence
- name: cylinder-sequence-bump-down
  object:
    shape: cylinder
    mass: 0.09078209647645798
  sensor_noise: 1.0
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 7.724981872564736
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 3.65822854274048
    onset: 1.32
    duration: 1.8033755019741065
    rise: 0.6925956003126941
    off_axis_deg: 10.859988358916173
    tremor: 0.03187870349378153
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.923375501974107
    duration: 1.7021005223270733
    rise: 0.5463142549823535
    off_axis_deg: 0.4764356519148416
    tremor: 0.008773755905918055
  label: sequence
- name: cylinder-sequence-bump-twist
  object:
    shape: cylinder
    mass: 0.04100328751489414
  sensor_noise: 1.0
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 4.275175095800446
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: torque
    axis: -pitch
    magnitude: 0.02427349808763528
    onset: 1.32
    duration: 1.1797887756846093
    rise: 0.4988810101007318
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.2997887756846094
    duration: 1.5716314176986237
    rise: 0.7578114170858192
    off_axis_deg: 5.1320345691319
    tremor: 0.006948792553938681
  label: sequence
- name: octagonal_prism-back-0
  object:
    shape: octagonal_prism
    mass: 0.07919451258785326
  grasp_force: 1.779177283394775
  sensor_noise: 1.3458197660929818
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.7626005430700395
    onset: 0.5
    duration: 1.2966530893090162
    rise: 0.3455538975026521
    off_axis_deg: 10.413094526831433
    tremor: 0.05879898063773251
  label: back
- name: octagonal_prism-back-1
  object:
    shape: octagonal_prism
    mass: 0.05866779511776854
  grasp_force: 2.1990436340317965
  sensor_noise: 0.9709684281971137
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.7215531301109532
    onset: 0.5
    duration: 1.5259419236167253
    rise: 0.43271603826446164
    off_axis_deg: 12.15887308820829
    tremor: 0.018099648927986465
  label: back
- name: octagonal_prism-back-2
  object:
    shape: octagonal_prism
    mass: 0.059752846626577795
  grasp_force: 1.8373832187905088
  sensor_noise: 0.9154178727753375
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.5170670152874735
    onset: 0.5
    duration: 2.1316219073952274
    rise: 0.6576693956984033
    off_axis_deg: 19.002600812540965
    tremor: 0.016406835752627132
  label: back
- name: octagonal_prism-back-3
  object:
    shape: octagonal_prism
    mass: 0.05259676215766874
  grasp_force: 2.2445887767354833
  sensor_noise: 0.7084397378877137
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.7670390522277937
    onset: 0.5
    duration: 1.5568366927061055
    rise: 0.6567110281979984
    off_axis_deg: 8.784877785738736
    tremor: 0.05472477417425904
  label: back
- name: octagonal_prism-back-4
  object:
    shape: octagonal_prism
    mass: 0.09065012107674278
  grasp_force: 1.824890627229396
  sensor_noise: 0.6495559114469811
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.8040689004347508
    onset: 0.5
    duration: 1.9023265198609287
    rise: 0.6756277519640634
    off_axis_deg: 11.68403014012761
    tremor: 0.06086539971649833
  label: back
- name: octagonal_prism-back-5
  object:
    shape: octagonal_prism
    mass: 0.09937353480213743
  grasp_force: 2.088854893480071
  sensor_noise: 1.0478173062479137
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.4115152758243936
    onset: 0.5
    duration: 1.5890218061267594
    rise: 0.3049338952823822
    off_axis_deg: 5.102072167559408
    tremor: 0.02220809117310597
  label: back
- name: octagonal_prism-back-6
  object:
    shape: octagonal_prism
    mass: 0.06660081255689913
  grasp_force: 2.016559123000815
  sensor_noise: 1.1242220302356958
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.1923644299176477
    onset: 0.5
    duration: 1.994835648866922
    rise: 0.7734226098420081
    off_axis_deg: 0.3249084998438967
    tremor: 0.005101747332835043
  label: back
- name: octagonal_prism-back-7
  object:
    shape: octagonal_prism
    mass: 0.05193681287608402
  grasp_force: 1.868805724242248
  sensor_noise: 1.1994849789874928
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.6636844346283741
    onset: 0.5
    duration: 1.7495792711372733
    rise: 0.5445244411574837
    off_axis_deg: 1.6364607979348533
    tremor: 0.03138197728078189
  label: back
- name: octagonal_prism-back-8
  object:
    shape: octagonal_prism
    mass: 0.0878858248604
  grasp_force: 1.984995211461308
  sensor_noise: 1.4991025326513943
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.830098899587166
    onset: 0.5
    duration: 1.8231556436135299
    rise: 0.3341425344764756
    off_axis_deg: 13.018981436530108
    tremor: 0.07844154292923614
  label: back
- name: octagonal_prism-back-9
  object:
    shape: octagonal_prism
    mass: 0.09003247065448898
  grasp_force: 2.160928215341893
  sensor_noise: 1.2187913616670947
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.9885680324542636
    onset: 0.5
    duration: 1.9566381130306896
    rise: 0.5444457950065851
    off_axis_deg: 0.26842759164807495
    tremor: 0.06379204120435535
  label: back
- name: octagonal_prism-back-10
  object:
    shape: octagonal_prism
    mass: 0.09640238100776878
  grasp_force: 1.8991041948905303
  sensor_noise: 1.6999256025154583
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.427782240096292
    onset: 0.5
    duration: 1.6978812440064701
    rise: 0.4575666798767284
    off_axis_deg: 1.1153239097564138
    tremor: 0.03005312295200936
  label: back
- name: octagonal_prism-back-11
  object:
    shape: octagonal_prism
    mass: 0.041154577108389837
  grasp_force: 2.1495911967077355
  sensor_noise: 1.8062667723658359
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.1053827416166975
    onset: 0.5
    duration: 1.8715698122585664
    rise: 0.7976650089536945
    off_axis_deg: 10.491212778105554
    tremor: 0.03547972389223836
  label: back
- name: octagonal_prism-back-12
  object:
    shape: octagonal_prism
    mass: 0.05758838222866576
  grasp_force: 2.246155090765234
  sensor_noise: 1.0912752894222026
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.2660020432204266
    onset: 0.5
    duration: 2.130238136007879
    rise: 0.7373973084896737
    off_axis_deg: 13.31216498733909
    tremor: 0.037539426740842194
  label: back
- name: octagonal_prism-back-13
  object:
    shape: octagonal_prism
    mass: 0.08297871914334727
  grasp_force: 2.135278963322989
  sensor_noise: 1.8040625478737287
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.118487734677903
    onset: 0.5
    duration: 1.811448557519499
    rise: 0.47648200057023565
    off_axis_deg: 10.295316889169133
    tremor: 0.04962888260589506
  label: back
- name: octagonal_prism-back-14
  object:
    shape: octagonal_prism
    mass: 0.05412737855624236
  grasp_force: 2.285659363025021
  sensor_noise: 1.4539577513265554
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.9807571651329754
    onset: 0.5
    duration: 1.9417310357822937
    rise: 0.5903284220468987
    off_axis_deg: 1.9179982474689528
    tremor: 0.029604724094587365
  label: back
- name: octagonal_prism-back-15
  object:
    shape: octagonal_prism
    mass: 0.0759184115287912
  grasp_force: 2.296515969748421
  sensor_noise: 1.2747095175131826
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.880794100198498
    onset: 0.5
    duration: 1.3866421044321855
    rise: 0.2015123204869337
    off_axis_deg: 1.3003167388645087
    tremor: 0.02759154840954728
  label: back
- name: octagonal_prism-back-16
  object:
    shape: octagonal_prism
    mass: 0.09752916989754383
  grasp_force: 1.8987352850543198
  sensor_noise: 1.3333822691689459
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.4503390113089707
    onset: 0.5
    duration: 1.5366982467860941
    rise: 0.3961841165152007
    off_axis_deg: 6.580989838157629
    tremor: 0.007615265006757044
  label: back
- name: octagonal_prism-back-17
  object:
    shape: octagonal_prism
    mass: 0.056978644347435194
  grasp_force: 2.072422118114011
  sensor_noise: 1.2716698594588494
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.2877030613623552
    onset: 0.5
    duration: 1.528779404700662
    rise: 0.4662732650292783
    off_axis_deg: 10.384625474142508
    tremor: 0.045823207079262136
  label: back
- name: octagonal_prism-back-18
  object:
    shape: octagonal_prism
    mass: 0.08289610982241498
  grasp_force: 2.2782540719112
  sensor_noise: 0.8375467948780628
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.940741870647018
    onset: 0.5
    duration: 2.150425531283201
    rise: 0.7855717194033873
    off_axis_deg: 14.3003304692187
    tremor: 0.005468076349102775
  label: back
- name: octagonal_prism-back-19
  object:
    shape: octagonal_prism
    mass: 0.08680706331239707
  grasp_force: 2.066758075490716
  sensor_noise: 0.874518243017591
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.3344096346016237
    onset: 0.5
    duration: 1.3701200148737023
    rise: 0.34530033769477686
    off_axis_deg: 7.9869585285352755
    tremor: 0.04246075154304487
  label: back
- name: octagonal_prism-back-20
  object:
    shape: octagonal_prism
    mass: 0.08742233992499797
  grasp_force: 1.938725265187101
  sensor_noise: 0.5422563466421675
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.0066040772004716
    onset: 0.5
    duration: 1.7443805621413908
    rise: 0.6144194096237615
    off_axis_deg: 13.097361209139445
    tremor: 0.04920235630526293
  label: back
- name: octagonal_prism-back-21
  object:
    shape: octagonal_prism
    mass: 0.0887845753818507
  grasp_force: 2.2667428554581135
  sensor_noise: 0.9994073986576378
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.459485914140261
    onset: 0.5
    duration: 2.025589493698899
    rise: 0.6351835941316298
    off_axis_deg: 15.943012671169043
    tremor: 0.04173638449670195
  label: back
- name: octagonal_prism-back-22
  object:
    shape: octagonal_prism
    mass: 0.08705127996792236
  grasp_force: 1.8417396222494873
  sensor_noise: 1.2697737832306388
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.5995208994061199
    onset: 0.5
    duration: 1.9322845346170394
    rise: 0.5274772410240487
    off_axis_deg: 8.868593820306529
    tremor: 0.03185843672880626
  label: back
- name: octagonal_prism-back-23
  object:
    shape: octagonal_prism
    mass: 0.07516957511386996
  grasp_force: 2.0547556069083805
  sensor_noise: 1.0082723326505918
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.21104486064625
    onset: 0.5
    duration: 1.7950736740692534
    rise: 0.6161826071749841
    off_axis_deg: 0.2670186820613596
    tremor: 0.005601003714238928
  label: back
- name: octagonal_prism-back-24
  object:
    shape: octagonal_prism
    mass: 0.045015572294421415
  grasp_force: 2.0712394962646794
  sensor_noise: 1.2729935451007448
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.484733734652914
    onset: 0.5
    duration: 1.8453739926053478
    rise: 0.4162572915017643
    off_axis_deg: 14.53038639881633
    tremor: 0.021716739078420363
  label: back
- name: octagonal_prism-back-25
  object:
    shape: octagonal_prism
    mass: 0.06107975193853039
  grasp_force: 2.2717738331619683
  sensor_noise: 1.0729898078530804
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.9352165138303072
    onset: 0.5
    duration: 1.462702268109463
    rise: 0.5042944782031002
    off_axis_deg: 12.984478156908345
    tremor: 0.018731793697065537
  label: back
- name: octagonal_prism-back-26
  object:
    shape: octagonal_prism
    mass: 0.09161360415922101
  grasp_force: 1.949643989829489
  sensor_noise: 1.9651155335012276
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.1363512685879207
    onset: 0.5
    duration: 1.3567060525868326
    rise: 0.2384671620765811
    off_axis_deg: 5.826504121097733
    tremor: 0.009953324893054002
  label: back
- name: octagonal_prism-back-27
  object:
    shape: octagonal_prism
    mass: 0.04482106670623434
  grasp_force: 2.1904794032898085
  sensor_noise: 0.7624927576356915
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.235797076156655
    onset: 0.5
    duration: 1.1750675418318948
    rise: 0.21930961039935035
    off_axis_deg: 7.395472155316643
    tremor: 0.0648109050274363
  label: back
- name: octagonal_prism-back-28
  object:
    shape: octagonal_prism
    mass: 0.07608418826611282
  grasp_force: 1.7894964675055776
  sensor_noise: 0.6930487567372334
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.369753004638936
    onset: 0.5
    duration: 1.6890848944129868
    rise: 0.5580615589822091
    off_axis_deg: 13.486204821861037
    tremor: 0.06334416311638426
  label: back
- name: octagonal_prism-back-29
  object:
    shape: octagonal_prism
    mass: 0.049669794690298134
  grasp_force: 2.093398944313946
  sensor_noise: 1.9651511466577343
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.8254625553984254
    onset: 0.5
    duration: 1.4887365504031063
    rise: 0.6118994688120053
    off_axis_deg: 11.523977132574267
    tremor: 0.01175050419416035
  label: back
- name: octagonal_prism-back-30
  object:
    shape: octagonal_prism
    mass: 0.08263846615614509
  grasp_force: 1.986964291187804
  sensor_noise: 0.5859479892697329
  perturbations:
  - kind: pull
    direction: back
    magnitude: 2.560624826394281
    onset: 0.5
    duration: 1.2328425179757794
    rise: 0.33142195672938823
    off_axis_deg: 6.651885979135203
    tremor: 0.07994080994867876
  label: back
- name: octagonal_prism-back-31
  object:
    shape: octagonal_prism
    mass: 0.05318731722121178
  grasp_force: 2.0443050015662427
  sensor_noise: 0.5066369446591934
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.372751188669195
    onset: 0.5
    duration: 1.6225059758657805
    rise: 0.7686572461319121
    off_axis_deg: 3.2815516824768265
    tremor: 0.04711279150761618
  label: back
- name: octagonal_prism-back-32
  object:
    shape: octagonal_prism
    mass: 0.049493442948629736
  grasp_force: 1.8911811452654146
  sensor_noise: 1.6802879022036867
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.557621294230163
    onset: 0.5
    duration: 1.4437787019453392
    rise: 0.6143834790993288
    off_axis_deg: 4.24888158139209
    tremor: 0.009570236981170037
  label: back
- name: octagonal_prism-back-33
  object:
    shape: octagonal_prism
    mass: 0.0738129359727401
  grasp_force: 2.147920174556165
  sensor_noise: 1.222396054286867
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.302470867718709
    onset: 0.5
    duration: 1.5878100636115176
    rise: 0.6835952105530372
    off_axis_deg: 1.2623183129833349
    tremor: 0.03255294011066289
  label: back
- name: octagonal_prism-back-34
  object:
    shape: octagonal_prism
    mass: 0.05190095107504315
  grasp_force: 2.2550602775574022
  sensor_noise: 0.7328665903820488
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.2730535012626971
    onset: 0.5
    duration: 1.64830950651903
    rise: 0.6818287303623994
    off_axis_deg: 6.829307337436985
    tremor: 0.07287800248411846
  label: back
- name: octagonal_prism-back-35
  object:
    shape: octagonal_prism
    mass: 0.09762224241174396
  grasp_force: 2.0931896914211543
  sensor_noise: 1.0788418010493586
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.1903949839687398
    onset: 0.5
    duration: 1.581997594306355
    rise: 0.7207652269774731
    off_axis_deg: 7.083703797213401
    tremor: 0.010698804161295188
  label: back
- name: octagonal_prism-back-36
  object:
    shape: octagonal_prism
    mass: 0.08832810876120445
  grasp_force: 1.835275608769222
  sensor_noise: 1.0173492904845063
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.2408757803684907
    onset: 0.5
    duration: 1.927279931793433
    rise: 0.5869230620995257
    off_axis_deg: 15.057515615928537
    tremor: 0.0742533076886139
  label: back
- name: octagonal_prism-back-37
  object:
    shape: octagonal_prism
    mass: 0.07186129527565176
  grasp_force: 1.928077995741708
  sensor_noise: 0.5814765339072703
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.8176090408959307
    onset: 0.5
    duration: 1.1527657259949795
    rise: 0.2805325704702166
    off_axis_deg: 0.04470496140968949
    tremor: 0.034460248631343546
  label: back
- name: octagonal_prism-back-38
  object:
    shape: octagonal_prism
    mass: 0.04695491256873163
  grasp_force: 1.892889706059152
  sensor_noise: 0.9601614644129881
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.1539655327956244
    onset: 0.5
    duration: 1.474053053707575
    rise: 0.44818555739601995
    off_axis_deg: 4.6003973958214335
    tremor: 0.052991117436872404
  label: back
- name: octagonal_prism-back-39
  object:
    shape: octagonal_prism
    mass: 0.046607329694473384
  grasp_force: 1.9070732897875533
  sensor_noise: 0.7319762732221646
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.291691448010317
    onset: 0.5
    duration: 1.5406123232888824
    rise: 0.21529592101208722
    off_axis_deg: 17.151942983340593
    tremor: 0.051593903503009804
  label: back
- name: octagonal_prism-back-40
  object:
    shape: octagonal_prism
    mass: 0.08984375645893346
  grasp_force: 1.9589283973928786
  sensor_noise: 1.2284851235806606
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.2847320341411725
    onset: 0.5
    duration: 1.8870143296872544
    rise: 0.49073029659439377
    off_axis_deg: 17.060344145649594
    tremor: 0.07876745203936017
  label: back
- name: octagonal_prism-back-41
  object:
    shape: octagonal_prism
    mass: 0.0913535303346768
  grasp_force: 2.2594701771642822
  sensor_noise: 1.9662959000287263
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.285965096667392
    onset: 0.5
    duration: 1.6305950732651886
    rise: 0.43852486486521897
    off_axis_deg: 15.525894253600395
    tremor: 0.07666191592571994
  label: back
- name: octagonal_prism-back-42
  object:
    shape: octagonal_prism
    mass: 0.056066659302565415
  grasp_force: 1.902091354696376
  sensor_noise: 1.9397089397012515
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.6877268428016423
    onset: 0.5
    duration: 2.1627758586860386
    rise: 0.6846904696094203
    off_axis_deg: 0.6143743856755579
    tremor: 0.0006428689557427703
  label: back
- name: octagonal_prism-back-43
  object:
    shape: octagonal_prism
    mass: 0.05127513106458158
  grasp_force: 1.8156705675557372
  sensor_noise: 0.9381602248782788
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.68027580263888
    onset: 0.5
    duration: 1.6591065297736796
    rise: 0.5618135616607979
    off_axis_deg: 4.238223557484835
    tremor: 0.03625281789457557
  label: back
- name: octagonal_prism-back-44
  object:
    shape: octagonal_prism
    mass: 0.048824674296159866
  grasp_force: 2.2257738720761884
  sensor_noise: 0.9976831824692787
  perturbations:
  - kind: pull
    direction: back
    magnitude: 4.667923026747399
    onset: 0.5
    duration: 1.696503829434443
    rise: 0.5458536425036808
    off_axis_deg: 9.370014914598714
    tremor: 0.049508198047843156
  label: back
- name: octagonal_prism-back-45
  object:
    shape: octagonal_prism
    mass: 0.09214796540867287
  grasp_force: 1.7607552934958077
  sensor_noise: 1.5221322599044
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.6068712372506835
    onset: 0.5
    duration: 1.8305197928771377
    rise: 0.40279190647086005
    off_axis_deg: 18.456346657272167
    tremor: 0.011087236244477819
  label: back
- name: octagonal_prism-back-46
  object:
    shape: octagonal_prism
    mass: 0.06872652537214735
  grasp_force: 2.2969015133429505
  sensor_noise: 1.5609103710814856
  perturbations:
  - kind: pull
    direction: back
    magnitude: 1.6867418767192182
    onset: 0.5
    duration: 1.9332280187837585
    rise: 0.4431181941947371
    off_axis_deg: 12.193606978567981
    tremor: 0.031037321673602538
  label: back
- name: octagonal_prism-back-47
  object:
    shape: octagonal_prism
    mass: 0.05500213360982384
  grasp_force: 2.2642800835646577
  sensor_noise: 1.4782064108353077
  perturbations:
  - kind: pull
    direction: back
    magnitude: 3.5454443485588203
    onset: 0.5
    duration: 1.5459635436340828
    rise: 0.2051534713159969
    off_axis_deg: 10.036071254650833
    tremor: 0.010181104061268789
  label: back
- name: octagonal_prism-front-0
  object:
    shape: octagonal_prism
    mass: 0.062396648125785825
  grasp_force: 1.9876319342154283
  sensor_noise: 1.3110792407764578
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.3630837373403057
    onset: 0.5
    duration: 1.3953609906793354
    rise: 0.2592507242044635
    off_axis_deg: 4.659937624233521
    tremor: 0.004220297419595785
  label: front
- name: octagonal_prism-front-1
  object:
    shape: octagonal_prism
    mass: 0.04495189256280006
  grasp_force: 2.0055213514274675
  sensor_noise: 0.5233357494583187
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.1876769388201405
    onset: 0.5
    duration: 1.3460711875589866
    rise: 0.2786887207271489
    off_axis_deg: 8.766871485994393
    tremor: 0.03280245728865633
  label: front
- name: octagonal_prism-front-2
  object:
    shape: octagonal_prism
    mass: 0.044299777489730664
  grasp_force: 2.2418085287997584
  sensor_noise: 1.7763686691976792
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.570166922630541
    onset: 0.5
    duration: 1.8505777738116094
    rise: 0.43985612409997676
    off_axis_deg: 17.63741268566895
    tremor: 0.020070798954783236
  label: front
- name: octagonal_prism-front-3
  object:
    shape: octagonal_prism
    mass: 0.07040926332886567
  grasp_force: 2.2824082013287468
  sensor_noise: 1.2822580017353251
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.161194663027607
    onset: 0.5
    duration: 2.1189106214687143
    rise: 0.6981535909905616
    off_axis_deg: 10.241364596239874
    tremor: 0.06188585053321899
  label: front
- name: octagonal_prism-front-4
  object:
    shape: octagonal_prism
    mass: 0.04689769294722188
  grasp_force: 2.0580815769962997
  sensor_noise: 0.5433826020495289
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.500813705060261
    onset: 0.5
    duration: 2.0123423577886
    rise: 0.5630430413497955
    off_axis_deg: 3.2660743725132013
    tremor: 0.07463603673681961
  label: front
- name: octagonal_prism-front-5
  object:
    shape: octagonal_prism
    mass: 0.09340825751854617
  grasp_force: 2.038178609481254
  sensor_noise: 0.6107288050616987
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.220430532681828
    onset: 0.5
    duration: 1.7408200775023202
    rise: 0.7589359385120189
    off_axis_deg: 11.16897586043706
    tremor: 0.03703386544910698
  label: front
- name: octagonal_prism-front-6
  object:
    shape: octagonal_prism
    mass: 0.045791136218976874
  grasp_force: 1.9979708919613208
  sensor_noise: 0.5739757988866512
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.116681230529834
    onset: 0.5
    duration: 1.360206856054707
    rise: 0.2512440031302689
    off_axis_deg: 19.348070552042568
    tremor: 0.06080547369679414
  label: front
- name: octagonal_prism-front-7
  object:
    shape: octagonal_prism
    mass: 0.05078142406542312
  grasp_force: 2.048543861580235
  sensor_noise: 1.7483330562532267
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.924195073330679
    onset: 0.5
    duration: 1.8189044621165813
    rise: 0.3468932496838675
    off_axis_deg: 7.900259688458188
    tremor: 0.03128074915661867
  label: front
- name: octagonal_prism-front-8
  object:
    shape: octagonal_prism
    mass: 0.058541817872139024
  grasp_force: 2.170730352674906
  sensor_noise: 1.276623337284759
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.694252269367284
    onset: 0.5
    duration: 1.878221275482614
    rise: 0.4228544081336555
    off_axis_deg: 14.095297804101527
    tremor: 0.014656224485841527
  label: front
- name: octagonal_prism-front-9
  object:
    shape: octagonal_prism
    mass: 0.0761818402908901
  grasp_force: 1.85216233061386
  sensor_noise: 1.6083538619864473
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.028228808041931
    onset: 0.5
    duration: 1.7738643385265114
    rise: 0.5603574718272135
    off_axis_deg: 14.02048700066035
    tremor: 0.07747304460752302
  label: front
- name: octagonal_prism-front-10
  object:
    shape: octagonal_prism
    mass: 0.06953421948546498
  grasp_force: 2.2565122940804994
  sensor_noise: 1.0420529566839793
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.986517158793577
    onset: 0.5
    duration: 1.590905990753431
    rise: 0.3238056357903108
    off_axis_deg: 1.4831423239278663
    tremor: 0.07049991517078985
  label: front
- name: octagonal_prism-front-11
  object:
    shape: octagonal_prism
    mass: 0.08320597106975003
  grasp_force: 1.7095608667106172
  sensor_noise: 1.249099497061441
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.6313307390452247
    onset: 0.5
    duration: 2.262866329578851
    rise: 0.7999134815810514
    off_axis_deg: 8.771387210156977
    tremor: 0.06420476312809595
  label: front
- name: octagonal_prism-front-12
  object:
    shape: octagonal_prism
    mass: 0.09186166913629512
  grasp_force: 2.0516917921369635
  sensor_noise: 1.270306164317823
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.317641785545603
    onset: 0.5
    duration: 1.8033941596726035
    rise: 0.6671683804558048
    off_axis_deg: 9.097056522584241
    tremor: 0.06826254382612365
  label: front
- name: octagonal_prism-front-13
  object:
    shape: octagonal_prism
    mass: 0.09529406714027211
  grasp_force: 1.8061405458255386
  sensor_noise: 1.7813770733202436
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.74904273789717
    onset: 0.5
    duration: 1.2478887737483735
    rise: 0.4092866937284958
    off_axis_deg: 14.637056707253421
    tremor: 0.04474185930308182
  label: front
- name: octagonal_prism-front-14
  object:
    shape: octagonal_prism
    mass: 0.061367528814367654
  grasp_force: 1.9595723383279788
  sensor_noise: 1.8639149954555339
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.799608355040473
    onset: 0.5
    duration: 1.486250943791308
    rise: 0.3176781615664645
    off_axis_deg: 17.113059576898543
    tremor: 0.07453554882078581
  label: front
- name: octagonal_prism-front-15
  object:
    shape: octagonal_prism
    mass: 0.05551871335842612
  grasp_force: 1.7478387253743302
  sensor_noise: 0.7644677949053518
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.4771027824235183
    onset: 0.5
    duration: 1.2033644405487518
    rise: 0.23449640175819209
    off_axis_deg: 0.003166721275937867
    tremor: 0.06849530121618903
  label: front
- name: octagonal_prism-front-16
  object:
    shape: octagonal_prism
    mass: 0.09262662501526106
  grasp_force: 1.789230528239789
  sensor_noise: 0.884872135577009
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.111754914881445
    onset: 0.5
    duration: 1.9598509432868103
    rise: 0.7884784679615775
    off_axis_deg: 6.681484077820679
    tremor: 0.044301886536244145
  label: front
- name: octagonal_prism-front-17
  object:
    shape: octagonal_prism
    mass: 0.08531075892765952
  grasp_force: 1.7686208819243876
  sensor_noise: 0.675989466683439
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.009430533769258
    onset: 0.5
    duration: 1.6766289687613092
    rise: 0.2425796341771987
    off_axis_deg: 1.2081216222316815
    tremor: 0.04567433404579213
  label: front
- name: octagonal_prism-front-18
  object:
    shape: octagonal_prism
    mass: 0.08664660088943649
  grasp_force: 1.9286086720095876
  sensor_noise: 1.8975978467940968
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.316617134014218
    onset: 0.5
    duration: 1.3503828504919644
    rise: 0.45004348000865385
    off_axis_deg: 14.23215901516285
    tremor: 0.018988763335241767
  label: front
- name: octagonal_prism-front-19
  object:
    shape: octagonal_prism
    mass: 0.0659261171853463
  grasp_force: 2.0385856501331037
  sensor_noise: 1.2919785651961673
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.164546425553168
    onset: 0.5
    duration: 1.6422186261310343
    rise: 0.7763999080852957
    off_axis_deg: 14.20872174310676
    tremor: 0.014324632881130039
  label: front
- name: octagonal_prism-front-20
  object:
    shape: octagonal_prism
    mass: 0.061943523552471
  grasp_force: 1.7135972795530723
  sensor_noise: 0.6796525065715606
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.3956582958033756
    onset: 0.5
    duration: 2.107521309536995
    rise: 0.6316085743514469
    off_axis_deg: 10.854643318925831
    tremor: 0.06613273343351928
  label: front
- name: octagonal_prism-front-21
  object:
    shape: octagonal_prism
    mass: 0.0995582533766588
  grasp_force: 2.28724095834787
  sensor_noise: 1.2332503317818184
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.548335263214676
    onset: 0.5
    duration: 1.8009476986156894
    rise: 0.5467192806282828
    off_axis_deg: 7.138805503684731
    tremor: 0.062399998654089635
  label: front
- name: octagonal_prism-front-22
  object:
    shape: octagonal_prism
    mass: 0.07419152572276938
  grasp_force: 2.0319750851177374
  sensor_noise: 1.6693873984822383
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.52211996691493
    onset: 0.5
    duration: 1.5708155768473429
    rise: 0.7021738743853787
    off_axis_deg: 9.87939561339319
    tremor: 0.07081698675342535
  label: front
- name: octagonal_prism-front-23
  object:
    shape: octagonal_prism
    mass: 0.08422834382836974
  grasp_force: 2.055986492033301
  sensor_noise: 0.5939468564995909
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.107599548771245
    onset: 0.5
    duration: 1.681886417441853
    rise: 0.7844247568295224
    off_axis_deg: 1.3655279277919208
    tremor: 0.04963572151866186
  label: front
- name: octagonal_prism-front-24
  object:
    shape: octagonal_prism
    mass: 0.06894985626673002
  grasp_force: 2.26085671507966
  sensor_noise: 1.4355774927383675
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.090733146873521
    onset: 0.5
    duration: 2.00581479659623
    rise: 0.5381799586274103
    off_axis_deg: 9.066283295603647
    tremor: 0.021267401537740423
  label: front
- name: octagonal_prism-front-25
  object:
    shape: octagonal_prism
    mass: 0.06999986406133132
  grasp_force: 2.2676004840426724
  sensor_noise: 1.6337159895351507
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.212035519842548
    onset: 0.5
    duration: 1.3599599967209197
    rise: 0.2623443703081197
    off_axis_deg: 3.1543857520312346
    tremor: 0.053392324351966794
  label: front
- name: octagonal_prism-front-26
  object:
    shape: octagonal_prism
    mass: 0.04965592805370216
  grasp_force: 2.121946626566098
  sensor_noise: 1.4112965964148847
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.267143184527162
    onset: 0.5
    duration: 1.5681357716179298
    rise: 0.3395539971423739
    off_axis_deg: 12.061704357180247
    tremor: 0.025531952681544706
  label: front
- name: octagonal_prism-front-27
  object:
    shape: octagonal_prism
    mass: 0.055459386048607964
  grasp_force: 2.147772289221681
  sensor_noise: 1.3385627194656105
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.8046110656991634
    onset: 0.5
    duration: 1.9171294679923945
    rise: 0.47034564831970127
    off_axis_deg: 0.2900073528934177
    tremor: 0.07105059414870396
  label: front
- name: octagonal_prism-front-28
  object:
    shape: octagonal_prism
    mass: 0.0661719597509063
  grasp_force: 1.7195239747127886
  sensor_noise: 1.553464729367955
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.915767162288593
    onset: 0.5
    duration: 1.395008845986919
    rise: 0.29613908853634413
    off_axis_deg: 18.630412889097855
    tremor: 0.05489510031287117
  label: front
- name: octagonal_prism-front-29
  object:
    shape: octagonal_prism
    mass: 0.09338782599472308
  grasp_force: 2.2252087385092842
  sensor_noise: 1.5166019271801945
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.796871352124028
    onset: 0.5
    duration: 2.090973158671553
    rise: 0.7419171475612221
    off_axis_deg: 12.969748126458843
    tremor: 0.07531676796146733
  label: front
- name: octagonal_prism-front-30
  object:
    shape: octagonal_prism
    mass: 0.0796821145008487
  grasp_force: 2.1176479171485036
  sensor_noise: 1.2921171871287582
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.268881221483157
    onset: 0.5
    duration: 1.5191585624903157
    rise: 0.593733818365499
    off_axis_deg: 2.5606676561139174
    tremor: 0.04342413073044948
  label: front
- name: octagonal_prism-front-31
  object:
    shape: octagonal_prism
    mass: 0.07383342550073851
  grasp_force: 2.193586691972946
  sensor_noise: 1.684298429095071
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.6067098150779104
    onset: 0.5
    duration: 1.713270470821779
    rise: 0.6695092877574171
    off_axis_deg: 0.052687326679485835
    tremor: 0.07116446667568091
  label: front
- name: octagonal_prism-front-32
  object:
    shape: octagonal_prism
    mass: 0.0830581307815958
  grasp_force: 2.2581547006366782
  sensor_noise: 1.5652847314831333
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.4696623482388764
    onset: 0.5
    duration: 1.1318342617436108
    rise: 0.20615764266444825
    off_axis_deg: 6.881824961485883
    tremor: 0.03988280117073138
  label: front
- name: octagonal_prism-front-33
  object:
    shape: octagonal_prism
    mass: 0.054075863948313124
  grasp_force: 2.29804685307379
  sensor_noise: 0.5429793686241731
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.575199462460465
    onset: 0.5
    duration: 1.7879347064621571
    rise: 0.4597561993774989
    off_axis_deg: 9.00738578544393
    tremor: 0.007953101086909822
  label: front
- name: octagonal_prism-front-34
  object:
    shape: octagonal_prism
    mass: 0.060501136606572095
  grasp_force: 2.1084759584153185
  sensor_noise: 1.7930251004661113
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.056815021754645
    onset: 0.5
    duration: 2.1588267205316396
    rise: 0.7357004658590718
    off_axis_deg: 18.462838104941817
    tremor: 0.03677938285984322
  label: front
- name: octagonal_prism-front-35
  object:
    shape: octagonal_prism
    mass: 0.06568739440845436
  grasp_force: 1.9295704540099494
  sensor_noise: 1.500408417609596
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.8252675756233723
    onset: 0.5
    duration: 1.9463691304355197
    rise: 0.7879127927313379
    off_axis_deg: 5.903403520809521
    tremor: 0.0753096329131214
  label: front
- name: octagonal_prism-front-36
  object:
    shape: octagonal_prism
    mass: 0.07686590791222593
  grasp_force: 2.212370618641663
  sensor_noise: 1.3264879467976567
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.199989375990224
    onset: 0.5
    duration: 1.8435518543052205
    rise: 0.36181023655150557
    off_axis_deg: 7.239158420269427
    tremor: 0.06266036280765495
  label: front
- name: octagonal_prism-front-37
  object:
    shape: octagonal_prism
    mass: 0.0627808688168717
  grasp_force: 2.18031104473985
  sensor_noise: 0.7981965294367144
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.678896908723713
    onset: 0.5
    duration: 1.6642272752143181
    rise: 0.6341697013913934
    off_axis_deg: 0.7440404414293345
    tremor: 0.07519005653101109
  label: front
- name: octagonal_prism-front-38
  object:
    shape: octagonal_prism
    mass: 0.07369777919424306
  grasp_force: 1.8442235451412239
  sensor_noise: 0.5626854043428765
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.2722837411888537
    onset: 0.5
    duration: 1.567409082768502
    rise: 0.40678041397459025
    off_axis_deg: 6.302828554279072
    tremor: 0.049213395790100534
  label: front
- name: octagonal_prism-front-39
  object:
    shape: octagonal_prism
    mass: 0.08630493520806518
  grasp_force: 1.9427485854932036
  sensor_noise: 1.5880241716545913
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.3943706115646255
    onset: 0.5
    duration: 1.7110303492969614
    rise: 0.7634621670910899
    off_axis_deg: 12.738969924186726
    tremor: 0.05804221395056036
  label: front
- name: octagonal_prism-front-40
  object:
    shape: octagonal_prism
    mass: 0.09260379381286779
  grasp_force: 1.8900337693275153
  sensor_noise: 1.7307940378682378
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.563173811832482
    onset: 0.5
    duration: 2.247930051233927
    rise: 0.7896456667952179
    off_axis_deg: 17.487381827597694
    tremor: 0.024387941361048906
  label: front
- name: octagonal_prism-front-41
  object:
    shape: octagonal_prism
    mass: 0.07687537732199108
  grasp_force: 2.0694422206528005
  sensor_noise: 0.6845576182268813
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.357014056947431
    onset: 0.5
    duration: 1.7706227154910406
    rise: 0.424434956267087
    off_axis_deg: 19.257464205443608
    tremor: 0.004022971150850276
  label: front
- name: octagonal_prism-front-42
  object:
    shape: octagonal_prism
    mass: 0.08985306724690093
  grasp_force: 2.0595268974492456
  sensor_noise: 1.6075854983389726
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.120531846321411
    onset: 0.5
    duration: 1.9454418989924245
    rise: 0.6280275911305673
    off_axis_deg: 8.164730321281922
    tremor: 0.07381323296742344
  label: front
- name: octagonal_prism-front-43
  object:
    shape: octagonal_prism
    mass: 0.05671572871761319
  grasp_force: 2.2071231392067103
  sensor_noise: 1.4162066715875923
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.1926793924449077
    onset: 0.5
    duration: 1.1505398275731817
    rise: 0.24485971542404023
    off_axis_deg: 16.323297731232106
    tremor: 0.0529121831897533
  label: front
- name: octagonal_prism-front-44
  object:
    shape: octagonal_prism
    mass: 0.08189108337687173
  grasp_force: 2.243291965116044
  sensor_noise: 1.8965081769826964
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.6677858845174445
    onset: 0.5
    duration: 2.128471161466713
    rise: 0.6545977622489612
    off_axis_deg: 16.678468281096027
    tremor: 0.006637184882154284
  label: front
- name: octagonal_prism-front-45
  object:
    shape: octagonal_prism
    mass: 0.05428030732269306
  grasp_force: 2.1775696567035405
  sensor_noise: 0.9491883005818558
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.4675328139329817
    onset: 0.5
    duration: 1.8569883443136033
    rise: 0.6255117368962197
    off_axis_deg: 19.92683116820557
    tremor: 0.0636688622768423
  label: front
- name: octagonal_prism-front-46
  object:
    shape: octagonal_prism
    mass: 0.062496968679199544
  grasp_force: 1.735538568939168
  sensor_noise: 1.5411023384214724
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.786269343508254
    onset: 0.5
    duration: 1.847109510855575
    rise: 0.4930354036248767
    off_axis_deg: 12.26838795503921
    tremor: 0.04609531434271684
  label: front
- name: octagonal_prism-front-47
  object:
    shape: octagonal_prism
    mass: 0.0807371510928524
  grasp_force: 2.076376052915514
  sensor_noise: 0.8338664052800683
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.227055372777217
    onset: 0.5
    duration: 1.632584187193352
    rise: 0.7036226901532745
    off_axis_deg: 7.1370847055211435
    tremor: 0.044687157266894956
  label: front
- name: octagonal_prism-up-0
  object:
    shape: octagonal_prism
    mass: 0.06338798375609414
  grasp_force: 1.7458535952042404
  sensor_noise: 1.3742524240363703
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.650831993017866
    onset: 0.5
    duration: 1.4621728596081027
    rise: 0.6465740430123406
    off_axis_deg: 5.908252658942752
    tremor: 0.016744630647100234
  label: up
- name: octagonal_prism-up-1
  object:
    shape: octagonal_prism
    mass: 0.06740755557815477
  grasp_force: 1.7787270212353525
  sensor_noise: 1.150182756317803
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.7418115265868166
    onset: 0.5
    duration: 1.9338422701033653
    rise: 0.5946017516059771
    off_axis_deg: 1.3818456519608202
    tremor: 0.03777592392506009
  label: up
- name: octagonal_prism-up-2
  object:
    shape: octagonal_prism
    mass: 0.07787299746385157
  grasp_force: 2.247414271976392
  sensor_noise: 1.0326171112407894
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.252544747404748
    onset: 0.5
    duration: 1.6540132863633314
    rise: 0.23862446603123538
    off_axis_deg: 8.757220563220574
    tremor: 0.06406189777574568
  label: up
- name: octagonal_prism-up-3
  object:
    shape: octagonal_prism
    mass: 0.09405171756557837
  grasp_force: 1.7766597008411082
  sensor_noise: 1.8213100295790141
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.6059735661120027
    onset: 0.5
    duration: 1.3087568690162323
    rise: 0.20601050388016548
    off_axis_deg: 15.664171621238207
    tremor: 0.07213045726723069
  label: up
- name: octagonal_prism-up-4
  object:
    shape: octagonal_prism
    mass: 0.09656278838168979
  grasp_force: 2.093300762396778
  sensor_noise: 1.8622941307991425
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.3196177675253007
    onset: 0.5
    duration: 2.082089393657987
    rise: 0.6801284701697441
    off_axis_deg: 6.44289011714442
    tremor: 0.040352779506757246
  label: up
- name: octagonal_prism-up-5
  object:
    shape: octagonal_prism
    mass: 0.04464070248627218
  grasp_force: 2.126279307540707
  sensor_noise: 1.364204109980847
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.7154049566028706
    onset: 0.5
    duration: 1.6773032029008283
    rise: 0.5479513248819985
    off_axis_deg: 3.9499360245380144
    tremor: 0.028124882795913936
  label: up
- name: octagonal_prism-up-6
  object:
    shape: octagonal_prism
    mass: 0.056204086875194265
  grasp_force: 1.8271028089718369
  sensor_noise: 0.6961241360288899
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.283595838177807
    onset: 0.5
    duration: 1.6621840582162
    rise: 0.365721430884413
    off_axis_deg: 18.227832352632237
    tremor: 0.019688921488426568
  label: up
- name: octagonal_prism-up-7
  object:
    shape: octagonal_prism
    mass: 0.07408575333817163
  grasp_force: 2.135732900155691
  sensor_noise: 0.8794535879921215
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.581277365686082
    onset: 0.5
    duration: 1.8157033488809495
    rise: 0.49288586746719737
    off_axis_deg: 7.5647037202658485
    tremor: 0.035908066201068144
  label: up
- name: octagonal_prism-up-8
  object:
    shape: octagonal_prism
    mass: 0.06319363544145534
  grasp_force: 1.97127623172269
  sensor_noise: 1.7152738845984037
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.289613629449467
    onset: 0.5
    duration: 1.3816313428666989
    rise: 0.3203682892851778
    off_axis_deg: 13.39658582334084
    tremor: 0.04556241169069942
  label: up
- name: octagonal_prism-up-9
  object:
    shape: octagonal_prism
    mass: 0.040921415399341014
  grasp_force: 2.171673579836728
  sensor_noise: 1.3593091477976982
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.2025801129188212
    onset: 0.5
    duration: 1.2973384295782193
    rise: 0.4555691961250213
    off_axis_deg: 17.288031192078545
    tremor: 0.047166892237911345
  label: up
- name: octagonal_prism-up-10
  object:
    shape: octagonal_prism
    mass: 0.0661381172134439
  grasp_force: 2.226422253335428
  sensor_noise: 1.1708389695612604
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.6840497596608426
    onset: 0.5
    duration: 1.3781065762093636
    rise: 0.21371188955673992
    off_axis_deg: 12.713836128873785
    tremor: 0.04182989948983726
  label: up
- name: octagonal_prism-up-11
  object:
    shape: octagonal_prism
    mass: 0.05199342695429808
  grasp_force: 1.9425955753963793
  sensor_noise: 1.6461369477339942
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.6534537281149424
    onset: 0.5
    duration: 1.8907770057726434
    rise: 0.5323527307439724
    off_axis_deg: 15.520481418709648
    tremor: 0.022936442657402082
  label: up
- name: octagonal_prism-up-12
  object:
    shape: octagonal_prism
    mass: 0.059131856661706686
  grasp_force: 1.887236115315801
  sensor_noise: 1.089561093999764
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.480360032086864
    onset: 0.5
    duration: 1.5236587652655087
    rise: 0.6398430542032878
    off_axis_deg: 5.963592262683822
    tremor: 0.05378668860465991
  label: up
- name: octagonal_prism-up-13
  object:
    shape: octagonal_prism
    mass: 0.07215690803080976
  grasp_force: 2.1712148633129424
  sensor_noise: 1.387755013361728
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.050549673572599
    onset: 0.5
    duration: 1.8511629963098348
    rise: 0.7367622718230744
    off_axis_deg: 8.82091081940228
    tremor: 0.01637389252534952
  label: up
- name: octagonal_prism-up-14
  object:
    shape: octagonal_prism
    mass: 0.08866739333431603
  grasp_force: 2.271536536847202
  sensor_noise: 1.8486772671158604
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.499559455892184
    onset: 0.5
    duration: 1.371513055699332
    rise: 0.5405587712984213
    off_axis_deg: 6.363784528570513
    tremor: 0.0048123162295754885
  label: up
- name: octagonal_prism-up-15
  object:
    shape: octagonal_prism
    mass: 0.07123332199855306
  grasp_force: 1.7456537514493546
  sensor_noise: 1.3025187809460816
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.5522574774971005
    onset: 0.5
    duration: 1.6584595826006825
    rise: 0.27755399806146563
    off_axis_deg: 7.723766423037979
    tremor: 0.05277942101510685
  label: up
- name: octagonal_prism-up-16
  object:
    shape: octagonal_prism
    mass: 0.0796680141434642
  grasp_force: 2.0497886454864362
  sensor_noise: 1.8274517622744664
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.7218043503609146
    onset: 0.5
    duration: 1.6534029647376918
    rise: 0.5931644744322563
    off_axis_deg: 4.00939872156621
    tremor: 0.0027620308029386643
  label: up
- name: octagonal_prism-up-17
  object:
    shape: octagonal_prism
    mass: 0.055790967895154864
  grasp_force: 2.06080224382503
  sensor_noise: 1.6101105452394564
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.80505390950322
    onset: 0.5
    duration: 1.6410180204462776
    rise: 0.20114920885373425
    off_axis_deg: 12.75840163112469
    tremor: 0.0775822076891566
  label: up
- name: octagonal_prism-up-18
  object:
    shape: octagonal_prism
    mass: 0.043218399347276476
  grasp_force: 1.8495407500624788
  sensor_noise: 0.6484854951711914
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.5837801898276815
    onset: 0.5
    duration: 2.1097041703009207
    rise: 0.6404850829390134
    off_axis_deg: 12.413310766716343
    tremor: 0.03282514872585928
  label: up
- name: octagonal_prism-up-19
  object:
    shape: octagonal_prism
    mass: 0.04720398577966246
  grasp_force: 1.8161075154547304
  sensor_noise: 1.0520163662796755
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.900491372881176
    onset: 0.5
    duration: 1.284292027461638
    rise: 0.3370140686529506
    off_axis_deg: 0.77564608447388
    tremor: 0.01250984063385709
  label: up
- name: octagonal_prism-up-20
  object:
    shape: octagonal_prism
    mass: 0.04184868280906953
  grasp_force: 1.7172277226064367
  sensor_noise: 0.6902881503661356
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.762572616541866
    onset: 0.5
    duration: 1.5223141881400686
    rise: 0.6696900439691433
    off_axis_deg: 10.274275304967158
    tremor: 0.04441899007396725
  label: up
- name: octagonal_prism-up-21
  object:
    shape: octagonal_prism
    mass: 0.0900607708879024
  grasp_force: 2.0293896594896688
  sensor_noise: 1.9451527663446182
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.6739248292394797
    onset: 0.5
    duration: 2.0798038414121365
    rise: 0.7652409965955524
    off_axis_deg: 15.231028100008196
    tremor: 0.07887663376199985
  label: up
- name: octagonal_prism-up-22
  object:
    shape: octagonal_prism
    mass: 0.07477986474256403
  grasp_force: 1.7998818626005808
  sensor_noise: 1.119946778272513
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.1835226287170717
    onset: 0.5
    duration: 1.5046451015206777
    rise: 0.5509540503367042
    off_axis_deg: 14.572158602616978
    tremor: 0.07431218124472237
  label: up
- name: octagonal_prism-up-23
  object:
    shape: octagonal_prism
    mass: 0.07717367543105431
  grasp_force: 1.9314118363803827
  sensor_noise: 1.9598674407932248
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.908572707475085
    onset: 0.5
    duration: 2.083303630768836
    rise: 0.6246901480084499
    off_axis_deg: 9.236253661056162
    tremor: 0.04705729294305048
  label: up
- name: octagonal_prism-up-24
  object:
    shape: octagonal_prism
    mass: 0.06389602511910267
  grasp_force: 2.009067631789651
  sensor_noise: 1.4270297700847225
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.7079190904319925
    onset: 0.5
    duration: 1.7584213896812488
    rise: 0.37796789366704703
    off_axis_deg: 14.552752645410344
    tremor: 0.01248141739328302
  label: up
- name: octagonal_prism-up-25
  object:
    shape: octagonal_prism
    mass: 0.04728439711669159
  grasp_force: 2.198417394972396
  sensor_noise: 1.0235477279496372
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.257464928575476
    onset: 0.5
    duration: 1.63373461555649
    rise: 0.757308102439249
    off_axis_deg: 17.95447885834034
    tremor: 0.0332253710314272
  label: up
- name: octagonal_prism-up-26
  object:
    shape: octagonal_prism
    mass: 0.07728969589762166
  grasp_force: 1.89229410426052
  sensor_noise: 1.4335427373482685
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.910840155310888
    onset: 0.5
    duration: 1.4737712962810727
    rise: 0.6362565123481951
    off_axis_deg: 18.88910031390762
    tremor: 0.04451476134718775
  label: up
- name: octagonal_prism-up-27
  object:
    shape: octagonal_prism
    mass: 0.048940113155147486
  grasp_force: 2.279976868993459
  sensor_noise: 1.672328400282106
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.7907117325026674
    onset: 0.5
    duration: 1.7331245494567562
    rise: 0.3200966883370616
    off_axis_deg: 7.882287966960407
    tremor: 0.004201961808162133
  label: up
- name: octagonal_prism-up-28
  object:
    shape: octagonal_prism
    mass: 0.04206332300269026
  grasp_force: 1.719051096612306
  sensor_noise: 1.9552232657048512
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.1102482240490477
    onset: 0.5
    duration: 1.3404406397560678
    rise: 0.5104530746113081
    off_axis_deg: 12.610457370043944
    tremor: 0.062006263796942775
  label: up
- name: octagonal_prism-up-29
  object:
    shape: octagonal_prism
    mass: 0.09272397801250695
  grasp_force: 1.7747560572475676
  sensor_noise: 1.233448059991829
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.625889392389829
    onset: 0.5
    duration: 1.7885234579763185
    rise: 0.3620773778749211
    off_axis_deg: 3.2500118762599683
    tremor: 0.07956737854130534
  label: up
- name: octagonal_prism-up-30
  object:
    shape: octagonal_prism
    mass: 0.0716701553191751
  grasp_force: 2.23471659297942
  sensor_noise: 0.7076464386635921
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.5249733070494034
    onset: 0.5
    duration: 1.4418322891648887
    rise: 0.3631271492409509
    off_axis_deg: 12.416510779951693
    tremor: 0.02693732252737586
  label: up
- name: octagonal_prism-up-31
  object:
    shape: octagonal_prism
    mass: 0.05602088071094645
  grasp_force: 2.172004555721337
  sensor_noise: 1.6473061570261391
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.580715005209828
    onset: 0.5
    duration: 2.082638789021024
    rise: 0.6016768020540628
    off_axis_deg: 19.141234745195803
    tremor: 0.05332365145312292
  label: up
- name: octagonal_prism-up-32
  object:
    shape: octagonal_prism
    mass: 0.06094245653314152
  grasp_force: 1.9759219097137701
  sensor_noise: 1.5095587901344587
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.51379816395121
    onset: 0.5
    duration: 1.9849603918583179
    rise: 0.6893049561350366
    off_axis_deg: 14.394413390628714
    tremor: 0.04254028173324418
  label: up
- name: octagonal_prism-up-33
  object:
    shape: octagonal_prism
    mass: 0.0767250442888508
  grasp_force: 2.2692072481355043
  sensor_noise: 0.8642511560809074
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.089564161557966
    onset: 0.5
    duration: 1.6104687321527795
    rise: 0.7179461601955712
    off_axis_deg: 5.082159091923408
    tremor: 0.01961307961266379
  label: up
- name: octagonal_prism-up-34
  object:
    shape: octagonal_prism
    mass: 0.07107408302717122
  grasp_force: 1.907892539676983
  sensor_noise: 1.3252141691383286
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.962985710817333
    onset: 0.5
    duration: 1.6837652805918264
    rise: 0.5333249548099485
    off_axis_deg: 18.140628229795496
    tremor: 0.07605056223699518
  label: up
- name: octagonal_prism-up-35
  object:
    shape: octagonal_prism
    mass: 0.09148768313418298
  grasp_force: 2.1833836547060423
  sensor_noise: 1.6752957875715566
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.0343058906008835
    onset: 0.5
    duration: 1.818245795407682
    rise: 0.4346088086763734
    off_axis_deg: 8.953131295462512
    tremor: 0.05627723380716839
  label: up
- name: octagonal_prism-up-36
  object:
    shape: octagonal_prism
    mass: 0.05407580072845898
  grasp_force: 1.7840010038382628
  sensor_noise: 1.9412865444214595
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.292776632658141
    onset: 0.5
    duration: 2.0011167024945498
    rise: 0.5349320351399137
    off_axis_deg: 13.843714093990423
    tremor: 0.06142066681949802
  label: up
- name: octagonal_prism-up-37
  object:
    shape: octagonal_prism
    mass: 0.055072647734357945
  grasp_force: 2.136785343674804
  sensor_noise: 1.8195560610559411
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.4910428719198197
    onset: 0.5
    duration: 1.6850059879285992
    rise: 0.3414460734728494
    off_axis_deg: 0.4068685526521043
    tremor: 0.010503133121410766
  label: up
- name: octagonal_prism-up-38
  object:
    shape: octagonal_prism
    mass: 0.06103003729948813
  grasp_force: 1.8209318973125797
  sensor_noise: 1.9271759846183274
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.1217005142557404
    onset: 0.5
    duration: 1.3358862885444545
    rise: 0.5205522231350548
    off_axis_deg: 11.028636019551639
    tremor: 0.04317565160835072
  label: up
- name: octagonal_prism-up-39
  object:
    shape: octagonal_prism
    mass: 0.06115207737174279
  grasp_force: 2.0097675361559637
  sensor_noise: 1.277332525654125
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.554827842206565
    onset: 0.5
    duration: 1.4301505244651949
    rise: 0.3205733823061132
    off_axis_deg: 7.501233964325658
    tremor: 0.013325331674743488
  label: up
- name: octagonal_prism-up-40
  object:
    shape: octagonal_prism
    mass: 0.054219138909272616
  grasp_force: 2.087026032773005
  sensor_noise: 0.9434029882683352
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.0574406833168357
    onset: 0.5
    duration: 1.6430366271172072
    rise: 0.32095964834665597
    off_axis_deg: 4.975105999256899
    tremor: 0.027018270596715823
  label: up
- name: octagonal_prism-up-41
  object:
    shape: octagonal_prism
    mass: 0.040010515530456356
  grasp_force: 1.9892220685990818
  sensor_noise: 1.8275329347782179
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.183145301172763
    onset: 0.5
    duration: 1.688403357269874
    rise: 0.7440792835112333
    off_axis_deg: 6.678113973318283
    tremor: 0.006592421872151979
  label: up
- name: octagonal_prism-up-42
  object:
    shape: octagonal_prism
    mass: 0.0730351157572367
  grasp_force: 2.099480232827438
  sensor_noise: 0.8403402074893781
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.2408366693084574
    onset: 0.5
    duration: 1.726053883032017
    rise: 0.7476016350314203
    off_axis_deg: 6.379786236382494
    tremor: 0.053970368022309596
  label: up
- name: octagonal_prism-up-43
  object:
    shape: octagonal_prism
    mass: 0.06266775182251746
  grasp_force: 1.801232081118542
  sensor_noise: 1.2071243262403304
  perturbations:
  - kind: pull
    direction: up
    magnitude: 3.730949409413392
    onset: 0.5
    duration: 1.4241020690381163
    rise: 0.3268359873312492
    off_axis_deg: 5.2817432917556095
    tremor: 0.012262560179739718
  label: up
- name: octagonal_prism-up-44
  object:
    shape: octagonal_prism
    mass: 0.04715850661259095
  grasp_force: 1.7818116454591912
  sensor_noise: 1.0558267558522996
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.11813685891641
    onset: 0.5
    duration: 1.4689770680197354
    rise: 0.43262256661209453
    off_axis_deg: 0.5350428606132329
    tremor: 0.023010054683492057
  label: up
- name: octagonal_prism-up-45
  object:
    shape: octagonal_prism
    mass: 0.0440736912145357
  grasp_force: 1.9003748865966565
  sensor_noise: 1.2500643203592132
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.374960750381744
    onset: 0.5
    duration: 1.5807959941517395
    rise: 0.36591108802398625
    off_axis_deg: 16.210154400221583
    tremor: 0.06455390475127068
  label: up
- name: octagonal_prism-up-46
  object:
    shape: octagonal_prism
    mass: 0.06344324813584534
  grasp_force: 1.9715037211398272
  sensor_noise: 1.7493976278802807
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.188571549678176
    onset: 0.5
    duration: 1.9471102667032483
    rise: 0.5449119260248588
    off_axis_deg: 19.443445350697573
    tremor: 0.06502933505829966
  label: up
- name: octagonal_prism-up-47
  object:
    shape: octagonal_prism
    mass: 0.07869527506629337
  grasp_force: 2.245358475368007
  sensor_noise: 1.8386349559722759
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.566040251402655
    onset: 0.5
    duration: 1.7281211314335754
    rise: 0.4405356759989266
    off_axis_deg: 6.332628554440058
    tremor: 0.06290452869966619
  label: up
- name: octagonal_prism-down-0
  object:
    shape: octagonal_prism
    mass: 0.05665120732333535
  grasp_force: 1.7397624068289728
  sensor_noise: 0.7191204779346303
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.266242887197095
    onset: 0.5
    duration: 1.1613825706661123
    rise: 0.22872369761385547
    off_axis_deg: 2.290919220171168
    tremor: 0.03633164695306194
  label: down
- name: octagonal_prism-down-1
  object:
    shape: octagonal_prism
    mass: 0.04913807935756577
  grasp_force: 2.1598134411004772
  sensor_noise: 1.464032142988341
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.723459407879854
    onset: 0.5
    duration: 1.2187861100788626
    rise: 0.35399943533759026
    off_axis_deg: 4.892956817849461
    tremor: 0.029502773897866652
  label: down
- name: octagonal_prism-down-2
  object:
    shape: octagonal_prism
    mass: 0.09389113576155628
  grasp_force: 2.036248260148252
  sensor_noise: 1.5345080668874316
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.529224096233063
    onset: 0.5
    duration: 1.5950948023691347
    rise: 0.5998737233253922
    off_axis_deg: 15.651993580867904
    tremor: 0.0036195243945248735
  label: down
- name: octagonal_prism-down-3
  object:
    shape: octagonal_prism
    mass: 0.05346037946351631
  grasp_force: 1.9468625014105998
  sensor_noise: 1.0026725692253193
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.728906368190468
    onset: 0.5
    duration: 1.5523347737606892
    rise: 0.2479728399141072
    off_axis_deg: 8.457929832704117
    tremor: 0.02393507720574686
  label: down
- name: octagonal_prism-down-4
  object:
    shape: octagonal_prism
    mass: 0.0452761479761903
  grasp_force: 2.196945350443568
  sensor_noise: 0.8945462356594729
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.10989948404083
    onset: 0.5
    duration: 2.2576997983994707
    rise: 0.7675997328671094
    off_axis_deg: 16.58593375963813
    tremor: 0.056628671339002
  label: down
- name: octagonal_prism-down-5
  object:
    shape: octagonal_prism
    mass: 0.09903133322723129
  grasp_force: 1.9882486258597543
  sensor_noise: 1.025423607143938
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.454865789253903
    onset: 0.5
    duration: 1.1434498170683058
    rise: 0.2565235290036219
    off_axis_deg: 1.5509783642354735
    tremor: 0.046495893899034434
  label: down
- name: octagonal_prism-down-6
  object:
    shape: octagonal_prism
    mass: 0.0441768322753149
  grasp_force: 1.7899776414775186
  sensor_noise: 0.9530079389997663
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.4085623900280222
    onset: 0.5
    duration: 1.5075544231423414
    rise: 0.3616912581810804
    off_axis_deg: 7.219602363416202
    tremor: 0.03405772087296104
  label: down
- name: octagonal_prism-down-7
  object:
    shape: octagonal_prism
    mass: 0.07904898014604454
  grasp_force: 1.8477114334876932
  sensor_noise: 1.7799580932823327
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.5326754133640876
    onset: 0.5
    duration: 1.5430025915973395
    rise: 0.25938604378391694
    off_axis_deg: 12.427268818140785
    tremor: 0.05675818074294719
  label: down
- name: octagonal_prism-down-8
  object:
    shape: octagonal_prism
    mass: 0.09678734754734719
  grasp_force: 1.943145177969881
  sensor_noise: 1.1549542544812952
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.9361226510417913
    onset: 0.5
    duration: 1.6398751903364512
    rise: 0.7721449104989087
    off_axis_deg: 14.015282558423666
    tremor: 0.0672262402727909
  label: down
- name: octagonal_prism-down-9
  object:
    shape: octagonal_prism
    mass: 0.05534102643714694
  grasp_force: 1.7350732539381484
  sensor_noise: 1.5144420650352637
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.473651656788377
    onset: 0.5
    duration: 1.613878438030071
    rise: 0.7290433891883554
    off_axis_deg: 7.358096593941501
    tremor: 0.04252412492821361
  label: down
- name: octagonal_prism-down-10
  object:
    shape: octagonal_prism
    mass: 0.0445446729898692
  grasp_force: 1.8805714401213516
  sensor_noise: 1.040995432643676
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.9289895106270354
    onset: 0.5
    duration: 1.518786404867135
    rise: 0.34486845214990536
    off_axis_deg: 12.506320290336784
    tremor: 0.06635661962922623
  label: down
- name: octagonal_prism-down-11
  object:
    shape: octagonal_prism
    mass: 0.0584555867980144
  grasp_force: 2.03476870650043
  sensor_noise: 0.7240990199473836
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.5076347147540634
    onset: 0.5
    duration: 1.8396499622459794
    rise: 0.5501381349853451
    off_axis_deg: 4.113745090760641
    tremor: 0.03535015845644535
  label: down
- name: octagonal_prism-down-12
  object:
    shape: octagonal_prism
    mass: 0.09436974156359705
  grasp_force: 1.817008743214621
  sensor_noise: 0.6888599717281849
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.362764042153138
    onset: 0.5
    duration: 2.0535174765583504
    rise: 0.639659833496552
    off_axis_deg: 3.0326027675811384
    tremor: 0.07692078256321613
  label: down
- name: octagonal_prism-down-13
  object:
    shape: octagonal_prism
    mass: 0.07790518352308316
  grasp_force: 2.2655544390026865
  sensor_noise: 0.7818167667937433
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.5499289347241723
    onset: 0.5
    duration: 1.9159487795575874
    rise: 0.7169727149076914
    off_axis_deg: 18.03110937317196
    tremor: 0.07136088607403131
  label: down
- name: octagonal_prism-down-14
  object:
    shape: octagonal_prism
    mass: 0.09600513780336756
  grasp_force: 2.2499050496506707
  sensor_noise: 1.133241121120287
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.571083552862133
    onset: 0.5
    duration: 1.45326018651227
    rise: 0.5413937669765578
    off_axis_deg: 0.7113911953540786
    tremor: 0.013755755864525687
  label: down
- name: octagonal_prism-down-15
  object:
    shape: octagonal_prism
    mass: 0.06891949748880906
  grasp_force: 1.8435006646032117
  sensor_noise: 1.3243309709522033
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.9655751179195229
    onset: 0.5
    duration: 1.3522543120588337
    rise: 0.3729508025399788
    off_axis_deg: 4.1827557200456145
    tremor: 0.0793485617177617
  label: down
- name: octagonal_prism-down-16
  object:
    shape: octagonal_prism
    mass: 0.06218740395971975
  grasp_force: 1.890511740311651
  sensor_noise: 0.5724634206031856
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.9891660025854936
    onset: 0.5
    duration: 1.4069596361146919
    rise: 0.4634260435383913
    off_axis_deg: 18.969207586539405
    tremor: 0.05790886639420127
  label: down
- name: octagonal_prism-down-17
  object:
    shape: octagonal_prism
    mass: 0.08795967907075995
  grasp_force: 2.0463295458107496
  sensor_noise: 1.7439104675579138
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.9799017663693608
    onset: 0.5
    duration: 1.130971905391192
    rise: 0.3094747631350059
    off_axis_deg: 11.118523623247674
    tremor: 0.02738291056818076
  label: down
- name: octagonal_prism-down-18
  object:
    shape: octagonal_prism
    mass: 0.073661044783973
  grasp_force: 2.2278160272486693
  sensor_noise: 1.115973389617201
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.875789559140693
    onset: 0.5
    duration: 1.7467938600990518
    rise: 0.529987751586692
    off_axis_deg: 16.574811724464066
    tremor: 0.05537901486844136
  label: down
- name: octagonal_prism-down-19
  object:
    shape: octagonal_prism
    mass: 0.05256913238996195
  grasp_force: 2.2472882971367323
  sensor_noise: 1.035239326649062
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.770039122964236
    onset: 0.5
    duration: 1.6778850579412559
    rise: 0.7163142856833997
    off_axis_deg: 12.767656111690082
    tremor: 0.017194927365409615
  label: down
- name: octagonal_prism-down-20
  object:
    shape: octagonal_prism
    mass: 0.08302557726090488
  grasp_force: 1.7229632938958552
  sensor_noise: 1.4165791113649984
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.8475354556511205
    onset: 0.5
    duration: 1.4729590627184648
    rise: 0.629571170299196
    off_axis_deg: 12.434850183663409
    tremor: 0.07447817161843709
  label: down
- name: octagonal_prism-down-21
  object:
    shape: octagonal_prism
    mass: 0.09605176937165652
  grasp_force: 1.835557596815401
  sensor_noise: 1.9574110755924756
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.0475811231046257
    onset: 0.5
    duration: 1.2219027736439458
    rise: 0.3083155959256074
    off_axis_deg: 15.687081179513545
    tremor: 0.0739958719707038
  label: down
- name: octagonal_prism-down-22
  object:
    shape: octagonal_prism
    mass: 0.05950558831868581
  grasp_force: 2.274256396687779
  sensor_noise: 1.4952687499157165
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.133058139040887
    onset: 0.5
    duration: 2.114049799847847
    rise: 0.6468766271740856
    off_axis_deg: 13.30468336065791
    tremor: 0.05388257688600158
  label: down
- name: octagonal_prism-down-23
  object:
    shape: octagonal_prism
    mass: 0.05567382202654069
  grasp_force: 2.250188684533131
  sensor_noise: 1.6514203895433859
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.5388799989893953
    onset: 0.5
    duration: 1.7277105447687007
    rise: 0.7656539290794071
    off_axis_deg: 12.802207154449565
    tremor: 0.04433871318095933
  label: down
- name: octagonal_prism-down-24
  object:
    shape: octagonal_prism
    mass: 0.05077584251858515
  grasp_force: 1.8847822860774974
  sensor_noise: 1.9589172919625093
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.1452992366966797
    onset: 0.5
    duration: 1.8562796091378242
    rise: 0.7914383594769674
    off_axis_deg: 14.395032594629534
    tremor: 0.0028970941913676017
  label: down
- name: octagonal_prism-down-25
  object:
    shape: octagonal_prism
    mass: 0.09593463305922749
  grasp_force: 1.9639620889506444
  sensor_noise: 0.6191245722011464
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.0140152204384005
    onset: 0.5
    duration: 1.2578306607251482
    rise: 0.44333264612302403
    off_axis_deg: 17.68898830448824
    tremor: 0.029274539026622987
  label: down
- name: octagonal_prism-down-26
  object:
    shape: octagonal_prism
    mass: 0.06883252683514768
  grasp_force: 1.892652728701205
  sensor_noise: 1.3907770428052644
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.301080671594957
    onset: 0.5
    duration: 1.5822063933291686
    rise: 0.41065916326582064
    off_axis_deg: 8.034935252672772
    tremor: 0.07003426303411121
  label: down
- name: octagonal_prism-down-27
  object:
    shape: octagonal_prism
    mass: 0.06039481093008707
  grasp_force: 1.7731980589595449
  sensor_noise: 1.5266187092442078
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.742872912257381
    onset: 0.5
    duration: 1.7243790547788762
    rise: 0.6593742847960464
    off_axis_deg: 9.00082146784495
    tremor: 0.05859123869413668
  label: down
- name: octagonal_prism-down-28
  object:
    shape: octagonal_prism
    mass: 0.06594255621936843
  grasp_force: 2.2983999581807932
  sensor_noise: 1.2182624679738765
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.159366506108761
    onset: 0.5
    duration: 1.1800556839101395
    rise: 0.3046388641690969
    off_axis_deg: 6.963012765856615
    tremor: 0.013612110099275272
  label: down
- name: octagonal_prism-down-29
  object:
    shape: octagonal_prism
    mass: 0.08654775893033083
  grasp_force: 2.1981164914073887
  sensor_noise: 1.6373596991633983
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.076508729944319
    onset: 0.5
    duration: 1.8901372854197067
    rise: 0.45737146188970934
    off_axis_deg: 6.502909190550108
    tremor: 0.027429924995606658
  label: down
- name: octagonal_prism-down-30
  object:
    shape: octagonal_prism
    mass: 0.09094362334193906
  grasp_force: 2.211569851167253
  sensor_noise: 0.9992729374587057
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.450312557679756
    onset: 0.5
    duration: 1.37617287996992
    rise: 0.5626299102481698
    off_axis_deg: 12.012561504705692
    tremor: 0.0712266660770537
  label: down
- name: octagonal_prism-down-31
  object:
    shape: octagonal_prism
    mass: 0.08839790680037712
  grasp_force: 2.1853979937701364
  sensor_noise: 1.8563343146464057
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.199881404558533
    onset: 0.5
    duration: 2.0455369343678766
    rise: 0.5722764641402283
    off_axis_deg: 16.590404407336116
    tremor: 0.04667132884625972
  label: down
- name: octagonal_prism-down-32
  object:
    shape: octagonal_prism
    mass: 0.06302847479261123
  grasp_force: 2.042774531499821
  sensor_noise: 1.746199339286667
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.4536756413137253
    onset: 0.5
    duration: 2.0396977376359975
    rise: 0.7767290431730609
    off_axis_deg: 10.232393586992302
    tremor: 0.021719389313797938
  label: down
- name: octagonal_prism-down-33
  object:
    shape: octagonal_prism
    mass: 0.052818501011663334
  grasp_force: 2.1965155456183028
  sensor_noise: 0.800209377168206
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.6418226075244227
    onset: 0.5
    duration: 1.6528920872995507
    rise: 0.7460806023539976
    off_axis_deg: 15.326911203488557
    tremor: 0.041241401172199516
  label: down
- name: octagonal_prism-down-34
  object:
    shape: octagonal_prism
    mass: 0.07306527551553108
  grasp_force: 2.204111849680206
  sensor_noise: 1.9749061859214119
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.8306179309952797
    onset: 0.5
    duration: 1.298672722303177
    rise: 0.42710940967886046
    off_axis_deg: 10.394988452563938
    tremor: 0.042333117422686514
  label: down
- name: octagonal_prism-down-35
  object:
    shape: octagonal_prism
    mass: 0.04391008323547856
  grasp_force: 1.959599509666518
  sensor_noise: 1.6215822212494384
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.23292071301753
    onset: 0.5
    duration: 1.4935855233721695
    rise: 0.22491223319433412
    off_axis_deg: 2.1348789722083383
    tremor: 0.06122744381085077
  label: down
- name: octagonal_prism-down-36
  object:
    shape: octagonal_prism
    mass: 0.0690014069386024
  grasp_force: 2.2723196440636264
  sensor_noise: 1.4982848357712428
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.581629792308375
    onset: 0.5
    duration: 1.7091687846540533
    rise: 0.520225884695104
    off_axis_deg: 5.877595750253897
    tremor: 0.04779549380276753
  label: down
- name: octagonal_prism-down-37
  object:
    shape: octagonal_prism
    mass: 0.05332495134378829
  grasp_force: 1.9612045282870822
  sensor_noise: 1.1061273407801753
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.1402592173177943
    onset: 0.5
    duration: 1.7959258355725498
    rise: 0.7947982198650942
    off_axis_deg: 4.544176220714061
    tremor: 0.06479945978115544
  label: down
- name: octagonal_prism-down-38
  object:
    shape: octagonal_prism
    mass: 0.07839131390968007
  grasp_force: 1.7105894079537818
  sensor_noise: 1.1576458555944433
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.050694051699631
    onset: 0.5
    duration: 1.70578524310993
    rise: 0.24575487085898393
    off_axis_deg: 16.663156163799286
    tremor: 0.018378627763615513
  label: down
- name: octagonal_prism-down-39
  object:
    shape: octagonal_prism
    mass: 0.05094706703145738
  grasp_force: 2.18916982529291
  sensor_noise: 1.9737467741953267
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.1188220300469633
    onset: 0.5
    duration: 1.5790405598216202
    rise: 0.22740954912786743
    off_axis_deg: 12.671522010957972
    tremor: 0.07963858781774343
  label: down
- name: octagonal_prism-down-40
  object:
    shape: octagonal_prism
    mass: 0.07544823340477383
  grasp_force: 2.002454623968343
  sensor_noise: 1.378624761453749
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.586567794120715
    onset: 0.5
    duration: 2.0930075613632764
    rise: 0.6715804079412564
    off_axis_deg: 12.990186717092179
    tremor: 0.022054281520574887
  label: down
- name: octagonal_prism-down-41
  object:
    shape: octagonal_prism
    mass: 0.04751881757524762
  grasp_force: 2.08542629177354
  sensor_noise: 1.4502904298450672
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.8073565813619084
    onset: 0.5
    duration: 1.564379829850726
    rise: 0.303186589449134
    off_axis_deg: 10.085642519735355
    tremor: 0.0522591274120098
  label: down
- name: octagonal_prism-down-42
  object:
    shape: octagonal_prism
    mass: 0.07461325433637628
  grasp_force: 1.7250140459042818
  sensor_noise: 1.584966760019153
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.1815568668906153
    onset: 0.5
    duration: 1.6153189716610714
    rise: 0.3973419750816297
    off_axis_deg: 2.216696922722141
    tremor: 0.05904155442066019
  label: down
- name: octagonal_prism-down-43
  object:
    shape: octagonal_prism
    mass: 0.0716637956308181
  grasp_force: 1.8160625680819047
  sensor_noise: 0.8337441981893793
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.318420708249857
    onset: 0.5
    duration: 1.9503699938950532
    rise: 0.5628269049244656
    off_axis_deg: 9.447322905216236
    tremor: 0.02173823582291404
  label: down
- name: octagonal_prism-down-44
  object:
    shape: octagonal_prism
    mass: 0.06466318449609817
  grasp_force: 2.039099218211585
  sensor_noise: 1.6482338481031873
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.2029458523199184
    onset: 0.5
    duration: 1.4831686012789176
    rise: 0.21780613096461537
    off_axis_deg: 1.2703888679216169
    tremor: 0.07768015392053643
  label: down
- name: octagonal_prism-down-45
  object:
    shape: octagonal_prism
    mass: 0.09751689328239427
  grasp_force: 2.2286702841282384
  sensor_noise: 1.9010847973027964
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.659078005802121
    onset: 0.5
    duration: 1.3170381434000333
    rise: 0.29258699060796184
    off_axis_deg: 7.3608979507893775
    tremor: 0.00456082238634866
  label: down
- name: octagonal_prism-down-46
  object:
    shape: octagonal_prism
    mass: 0.09470691105712177
  grasp_force: 2.1006861276667013
  sensor_noise: 1.8885955883024175
  perturbations:
  - kind: pull
    direction: down
    magnitude: 3.9106296344600904
    onset: 0.5
    duration: 2.0233842928210986
    rise: 0.7980254819446637
    off_axis_deg: 11.787560480314777
    tremor: 0.013186824822431093
  label: down
- name: octagonal_prism-down-47
  object:
    shape: octagonal_prism
    mass: 0.06777934653478969
  grasp_force: 2.0501708892061568
  sensor_noise: 1.1533550952938965
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.853848481568509
    onset: 0.5
    duration: 1.5616330170295996
    rise: 0.7251044780497751
    off_axis_deg: 4.3111896598472566
    tremor: 0.044062739790309426
  label: down
- name: octagonal_prism-joint_grasp-0
  object:
    shape: octagonal_prism
    mass: 0.08428726856772392
  grasp_force: 2.240231663978614
  sensor_noise: 1.132893330527537
  perturbations:
  - kind: hold
    magnitude: 0.37422185071528924
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.02903261514277266
  label: joint_grasp
- name: octagonal_prism-joint_grasp-1
  object:
    shape: octagonal_prism
    mass: 0.06462693806591184
  grasp_force: 1.90423521186555
  sensor_noise: 1.9934197455513973
  perturbations:
  - kind: hold
    magnitude: 0.15895574132251725
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06976145142259674
  label: joint_grasp
- name: octagonal_prism-joint_grasp-2
  object:
    shape: octagonal_prism
    mass: 0.08380001238723547
  grasp_force: 1.7057031945295715
  sensor_noise: 1.2577568682683744
  perturbations:
  - kind: hold
    magnitude: 0.44318289946848444
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.043340410704514096
  label: joint_grasp
- name: octagonal_prism-joint_grasp-3
  object:
    shape: octagonal_prism
    mass: 0.0781235134906712
  grasp_force: 2.0570604361716556
  sensor_noise: 1.9202852524637377
  perturbations:
  - kind: hold
    magnitude: 0.4453436645875751
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03972732946294163
  label: joint_grasp
- name: octagonal_prism-joint_grasp-4
  object:
    shape: octagonal_prism
    mass: 0.05617180524341585
  grasp_force: 2.1236189965118104
  sensor_noise: 1.9463763805675913
  perturbations:
  - kind: hold
    magnitude: 0.17080396332453784
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09582591749225002
  label: joint_grasp
- name: octagonal_prism-joint_grasp-5
  object:
    shape: octagonal_prism
    mass: 0.08900882932939358
  grasp_force: 1.8650104116942232
  sensor_noise: 1.3214365934671801
  perturbations:
  - kind: hold
    magnitude: 0.24148830325348603
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03705316446620738
  label: joint_grasp
- name: octagonal_prism-joint_grasp-6
  object:
    shape: octagonal_prism
    mass: 0.06698135746013548
  grasp_force: 1.8164984098181143
  sensor_noise: 0.7967094586087415
  perturbations:
  - kind: hold
    magnitude: 0.3209295889568765
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07495148907422201
  label: joint_grasp
- name: octagonal_prism-joint_grasp-7
  object:
    shape: octagonal_prism
    mass: 0.047012072780496204
  grasp_force: 2.078320460534029
  sensor_noise: 1.9164170728140684
  perturbations:
  - kind: hold
    magnitude: 0.4281166623375968
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08291223632600243
  label: joint_grasp
- name: octagonal_prism-joint_grasp-8
  object:
    shape: octagonal_prism
    mass: 0.05281983771311401
  grasp_force: 1.7436048997856375
  sensor_noise: 1.0381758980844646
  perturbations:
  - kind: hold
    magnitude: 0.2776150808034693
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.037789355682319045
  label: joint_grasp
- name: octagonal_prism-joint_grasp-9
  object:
    shape: octagonal_prism
    mass: 0.0514503184127742
  grasp_force: 1.8308007606047827
  sensor_noise: 0.7645477967982959
  perturbations:
  - kind: hold
    magnitude: 0.11110926874162806
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.02401315273467625
  label: joint_grasp
- name: octagonal_prism-joint_grasp-10
  object:
    shape: octagonal_prism
    mass: 0.04518002878912458
  grasp_force: 2.076285146650062
  sensor_noise: 0.6313250591728939
  perturbations:
  - kind: hold
    magnitude: 0.14705283006097827
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.050235623171347735
  label: joint_grasp
- name: octagonal_prism-joint_grasp-11
  object:
    shape: octagonal_prism
    mass: 0.07568935843283459
  grasp_force: 2.1821682801236286
  sensor_noise: 1.6028909968788982
  perturbations:
  - kind: hold
    magnitude: 0.29737758081934285
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.03144851949495239
  label: joint_grasp
- name: octagonal_prism-joint_grasp-12
  object:
    shape: octagonal_prism
    mass: 0.04936489940363014
  grasp_force: 2.288873619195762
  sensor_noise: 0.9568497435654935
  perturbations:
  - kind: hold
    magnitude: 0.25957758769377137
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08461965415007548
  label: joint_grasp
- name: octagonal_prism-joint_grasp-13
  object:
    shape: octagonal_prism
    mass: 0.05156340533573431
  grasp_force: 1.72613243982887
  sensor_noise: 1.470574404587106
  perturbations:
  - kind: hold
    magnitude: 0.4793748494776354
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09585122154840052
  label: joint_grasp
- name: octagonal_prism-joint_grasp-14
  object:
    shape: octagonal_prism
    mass: 0.08037200545997181
  grasp_force: 1.8794229527036903
  sensor_noise: 0.7877547160961258
  perturbations:
  - kind: hold
    magnitude: 0.4141466133553633
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.054749066300966
  label: joint_grasp
- name: octagonal_prism-joint_grasp-15
  object:
    shape: octagonal_prism
    mass: 0.07452711624903566
  grasp_force: 2.2987577527352876
  sensor_noise: 0.9799519604898093
  perturbations:
  - kind: hold
    magnitude: 0.4290531781150201
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.050277154579091
  label: joint_grasp
- name: octagonal_prism-joint_grasp-16
  object:
    shape: octagonal_prism
    mass: 0.0643543286533178
  grasp_force: 2.2310750183913575
  sensor_noise: 0.7929622028340337
  perturbations:
  - kind: hold
    magnitude: 0.46470506609035933
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.053062078068121354
  label: joint_grasp
- name: octagonal_prism-joint_grasp-17
  object:
    shape: octagonal_prism
    mass: 0.08982626603271807
  grasp_force: 2.119924151060932
  sensor_noise: 1.687816805780955
  perturbations:
  - kind: hold
    magnitude: 0.22407399503395312
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04933624819471415
  label: joint_grasp
- name: octagonal_prism-joint_grasp-18
  object:
    shape: octagonal_prism
    mass: 0.08897192932154827
  grasp_force: 1.8733136698906505
  sensor_noise: 1.6654921074450086
  perturbations:
  - kind: hold
    magnitude: 0.46930664975542413
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07879954573602509
  label: joint_grasp
- name: octagonal_prism-joint_grasp-19
  object:
    shape: octagonal_prism
    mass: 0.08897300571879638
  grasp_force: 1.935856641373931
  sensor_noise: 1.5838656588728839
  perturbations:
  - kind: hold
    magnitude: 0.12548746282255482
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0640466845574209
  label: joint_grasp
- name: octagonal_prism-joint_grasp-20
  object:
    shape: octagonal_prism
    mass: 0.09001935886006476
  grasp_force: 2.06065642111365
  sensor_noise: 0.8931453241423679
  perturbations:
  - kind: hold
    magnitude: 0.3432230228227189
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.026951224567783934
  label: joint_grasp
- name: octagonal_prism-joint_grasp-21
  object:
    shape: octagonal_prism
    mass: 0.04126168231740071
  grasp_force: 1.9027105569915759
  sensor_noise: 0.5276419129188988
  perturbations:
  - kind: hold
    magnitude: 0.3517878845209792
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07229105577083479
  label: joint_grasp
- name: octagonal_prism-joint_grasp-22
  object:
    shape: octagonal_prism
    mass: 0.06800516834461692
  grasp_force: 1.849912822205001
  sensor_noise: 0.7025080946556215
  perturbations:
  - kind: hold
    magnitude: 0.31793652642311043
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09582784542440459
  label: joint_grasp
- name: octagonal_prism-joint_grasp-23
  object:
    shape: octagonal_prism
    mass: 0.08797189617593745
  grasp_force: 1.8675898984041928
  sensor_noise: 0.9069744394120289
  perturbations:
  - kind: hold
    magnitude: 0.3498595081739897
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08414718687480867
  label: joint_grasp
- name: octagonal_prism-joint_grasp-24
  object:
    shape: octagonal_prism
    mass: 0.05289592155768125
  grasp_force: 2.204234883915804
  sensor_noise: 1.8222108781987414
  perturbations:
  - kind: hold
    magnitude: 0.3985423523152499
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.024837035949990156
  label: joint_grasp
- name: octagonal_prism-joint_grasp-25
  object:
    shape: octagonal_prism
    mass: 0.09661528071890668
  grasp_force: 1.7361720866753048
  sensor_noise: 1.6369349299464424
  perturbations:
  - kind: hold
    magnitude: 0.11036218826959959
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07393365676063197
  label: joint_grasp
- name: octagonal_prism-joint_grasp-26
  object:
    shape: octagonal_prism
    mass: 0.04625627912554375
  grasp_force: 2.250826535327797
  sensor_noise: 0.6167891352599612
  perturbations:
  - kind: hold
    magnitude: 0.3159184028968401
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.07787695947293374
  label: joint_grasp
- name: octagonal_prism-joint_grasp-27
  object:
    shape: octagonal_prism
    mass: 0.09713331471359588
  grasp_force: 2.0332195753118354
  sensor_noise: 0.6367726250532055
  perturbations:
  - kind: hold
    magnitude: 0.2313225844758125
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08799278928008443
  label: joint_grasp
- name: octagonal_prism-joint_grasp-28
  object:
    shape: octagonal_prism
    mass: 0.051180230187303194
  grasp_force: 1.8473174660473737
  sensor_noise: 1.2267685214667916
  perturbations:
  - kind: hold
    magnitude: 0.2535914374401501
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08584013595547331
  label: joint_grasp
- name: octagonal_prism-joint_grasp-29
  object:
    shape: octagonal_prism
    mass: 0.0974383659820311
  grasp_force: 2.060374343444554
  sensor_noise: 1.3998490009009987
  perturbations:
  - kind: hold
    magnitude: 0.2927386985031722
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.031139705406510565
  label: joint_grasp
- name: octagonal_prism-joint_grasp-30
  object:
    shape: octagonal_prism
    mass: 0.08304200402948655
  grasp_force: 1.7596688317851839
  sensor_noise: 0.9532458511880644
  perturbations:
  - kind: hold
    magnitude: 0.1875658565713564
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06860174845025756
  label: joint_grasp
- name: octagonal_prism-joint_grasp-31
  object:
    shape: octagonal_prism
    mass: 0.09824260480777194
  grasp_force: 2.144848890918354
  sensor_noise: 1.956894177495013
  perturbations:
  - kind: hold
    magnitude: 0.2021123394814549
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.08856986173665274
  label: joint_grasp
- name: octagonal_prism-joint_grasp-32
  object:
    shape: octagonal_prism
    mass: 0.07130991912457207
  grasp_force: 2.0284340005012678
  sensor_noise: 0.7642860027419351
  perturbations:
  - kind: hold
    magnitude: 0.4665615828975801
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.027848660089661782
  label: joint_grasp
- name: octagonal_prism-joint_grasp-33
  object:
    shape: octagonal_prism
    mass: 0.044979856519589884
  grasp_force: 1.8523104356193647
  sensor_noise: 1.4123138556138184
  perturbations:
  - kind: hold
    magnitude: 0.3548221650577986
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09226526130947818
  label: joint_grasp
- name: octagonal_prism-joint_grasp-34
  object:
    shape: octagonal_prism
    mass: 0.04316890684878628
  grasp_force: 1.8567839815737832
  sensor_noise: 0.9356041431285292
  perturbations:
  - kind: hold
    magnitude: 0.2049114999429872
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05784835059680664
  label: joint_grasp
- name: octagonal_prism-joint_grasp-35
  object:
    shape: octagonal_prism
    mass: 0.09384038838230334
  grasp_force: 2.1793527009160547
  sensor_noise: 1.4957293298195764
  perturbations:
  - kind: hold
    magnitude: 0.2953510989949556
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.0850855409822667
  label: joint_grasp
- name: octagonal_prism-joint_grasp-36
  object:
    shape: octagonal_prism
    mass: 0.07227903778462108
  grasp_force: 1.7662697256758428
  sensor_noise: 0.6896595211132037
  perturbations:
  - kind: hold
    magnitude: 0.419099195486093
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06763983241855942
  label: joint_grasp
- name: octagonal_prism-joint_grasp-37
  object:
    shape: octagonal_prism
    mass: 0.04997583360737434
  grasp_force: 2.143943543717052
  sensor_noise: 1.1105154293155142
  perturbations:
  - kind: hold
    magnitude: 0.10111350082494326
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.05840432410192431
  label: joint_grasp
- name: octagonal_prism-joint_grasp-38
  object:
    shape: octagonal_prism
    mass: 0.05103243551906543
  grasp_force: 2.095689557792152
  sensor_noise: 0.958189832216163
  perturbations:
  - kind: hold
    magnitude: 0.15959434491658034
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.026708513886869085
  label: joint_grasp
- name: octagonal_prism-joint_grasp-39
  object:
    shape: octagonal_prism
    mass: 0.09018180274784576
  grasp_force: 1.9816137249486443
  sensor_noise: 1.2777724411129474
  perturbations:
  - kind: hold
    magnitude: 0.43691727056798735
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06537414049057583
  label: joint_grasp
- name: octagonal_prism-joint_grasp-40
  object:
    shape: octagonal_prism
    mass: 0.056007615631387536
  grasp_force: 2.0662581886890354
  sensor_noise: 0.8239543518250254
  perturbations:
  - kind: hold
    magnitude: 0.3420376828183488
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.020514164767606927
  label: joint_grasp
- name: octagonal_prism-joint_grasp-41
  object:
    shape: octagonal_prism
    mass: 0.09472669546019838
  grasp_force: 1.7123465805728237
  sensor_noise: 1.2168098262193512
  perturbations:
  - kind: hold
    magnitude: 0.21292614665589182
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.06369977464648391
  label: joint_grasp
- name: octagonal_prism-joint_grasp-42
  object:
    shape: octagonal_prism
    mass: 0.0672272052521264
  grasp_force: 2.2865202173174684
  sensor_noise: 1.9712372994503191
  perturbations:
  - kind: hold
    magnitude: 0.39195306780555883
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.024834578256696976
  label: joint_grasp
- name: octagonal_prism-joint_grasp-43
  object:
    shape: octagonal_prism
    mass: 0.06450228920896803
  grasp_force: 2.294436367607692
  sensor_noise: 1.9387767207053013
  perturbations:
  - kind: hold
    magnitude: 0.2891526268430402
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09799471393481268
  label: joint_grasp
- name: octagonal_prism-joint_grasp-44
  object:
    shape: octagonal_prism
    mass: 0.08571492652537274
  grasp_force: 1.9769067570123542
  sensor_noise: 1.2887630700746802
  perturbations:
  - kind: hold
    magnitude: 0.4124685154755412
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.04338748916258773
  label: joint_grasp
- name: octagonal_prism-joint_grasp-45
  object:
    shape: octagonal_prism
    mass: 0.07342683183127163
  grasp_force: 2.1810095955178683
  sensor_noise: 0.5903995449625861
  perturbations:
  - kind: hold
    magnitude: 0.3922924976880141
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.051747110455726164
  label: joint_grasp
- name: octagonal_prism-joint_grasp-46
  object:
    shape: octagonal_prism
    mass: 0.05539928885491627
  grasp_force: 2.197816776301292
  sensor_noise: 1.134820781437914
  perturbations:
  - kind: hold
    magnitude: 0.10684379100294837
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09867486661355364
  label: joint_grasp
- name: octagonal_prism-joint_grasp-47
  object:
    shape: octagonal_prism
    mass: 0.09139381178811407
  grasp_force: 1.9934486576199228
  sensor_noise: 1.3353608390451057
  perturbations:
  - kind: hold
    magnitude: 0.4595065338096791
    onset: 0.5
    duration: 3.0
    rise: 0.3
    off_axis_deg: 0.0
    tremor: 0.09251301721966687
  label: joint_grasp
- name: octagonal_prism-twist-0
  object:
    shape: octagonal_prism
    mass: 0.04462274835720565
  grasp_force: 2.2430377796521683
  sensor_noise: 1.1115006468574533
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.03056547216008116
    onset: 0.5
    duration: 1.2279645186665444
    rise: 0.3782133248578156
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-1
  object:
    shape: octagonal_prism
    mass: 0.07973347188937678
  grasp_force: 2.104534332554411
  sensor_noise: 1.4825727966516278
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.014639157993474206
    onset: 0.5
    duration: 1.0767721696265788
    rise: 0.39556416890221524
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-2
  object:
    shape: octagonal_prism
    mass: 0.0508254291682553
  grasp_force: 2.0139657673042937
  sensor_noise: 1.175375188152289
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.025306572586880044
    onset: 0.5
    duration: 1.4327051904855725
    rise: 0.5575730887494772
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-3
  object:
    shape: octagonal_prism
    mass: 0.04194408829773366
  grasp_force: 2.253720859120844
  sensor_noise: 0.6416359953231121
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.0299941904461924
    onset: 0.5
    duration: 1.022152662075708
    rise: 0.25174080220600564
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-4
  object:
    shape: octagonal_prism
    mass: 0.07439871333743223
  grasp_force: 2.08562603850561
  sensor_noise: 0.9466601870296476
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.018039982763738072
    onset: 0.5
    duration: 1.6948282062707438
    rise: 0.5175569833834074
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-5
  object:
    shape: octagonal_prism
    mass: 0.08271346160526868
  grasp_force: 2.0838216331542845
  sensor_noise: 1.7830374175429275
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.013630697730742602
    onset: 0.5
    duration: 1.458838159734824
    rise: 0.5086842069900173
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-6
  object:
    shape: octagonal_prism
    mass: 0.06538694022742725
  grasp_force: 2.049588296839043
  sensor_noise: 1.4374677140976744
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.03005713177771846
    onset: 0.5
    duration: 1.2064128103523832
    rise: 0.2393276115685907
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-7
  object:
    shape: octagonal_prism
    mass: 0.056745065119949215
  grasp_force: 1.7476378410832807
  sensor_noise: 1.8807202343808564
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.025829423195511243
    onset: 0.5
    duration: 1.385880673749516
    rise: 0.47749392721677114
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-8
  object:
    shape: octagonal_prism
    mass: 0.04948190759693565
  grasp_force: 1.8126165545173427
  sensor_noise: 1.6958894252166057
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.03869127330333535
    onset: 0.5
    duration: 1.0669803856910014
    rise: 0.34739239547900963
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-9
  object:
    shape: octagonal_prism
    mass: 0.04946647129847874
  grasp_force: 1.8303196618572581
  sensor_noise: 0.8151392251038116
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.017348770197785145
    onset: 0.5
    duration: 1.3435884504185935
    rise: 0.45943232775151677
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-10
  object:
    shape: octagonal_prism
    mass: 0.09273690883542349
  grasp_force: 1.7708649894039756
  sensor_noise: 0.780494496464309
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.024127886086434007
    onset: 0.5
    duration: 1.1423657743753455
    rise: 0.417180563727263
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-11
  object:
    shape: octagonal_prism
    mass: 0.07616779781327712
  grasp_force: 2.052917702611566
  sensor_noise: 0.7255138296998134
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.027110132150849536
    onset: 0.5
    duration: 1.3420401880492108
    rise: 0.3867780476227901
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-12
  object:
    shape: octagonal_prism
    mass: 0.05625902945520156
  grasp_force: 1.8859059407622303
  sensor_noise: 0.7247895790537809
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.019294350247889808
    onset: 0.5
    duration: 0.9338129352553559
    rise: 0.2331610656908882
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-13
  object:
    shape: octagonal_prism
    mass: 0.08378134412214913
  grasp_force: 1.8397860891378024
  sensor_noise: 0.6418785698293208
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.018946092876090864
    onset: 0.5
    duration: 1.007352968330049
    rise: 0.36597103123170266
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-14
  object:
    shape: octagonal_prism
    mass: 0.08377111995106962
  grasp_force: 2.281888159305944
  sensor_noise: 1.1419599382775394
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.03719515724324734
    onset: 0.5
    duration: 1.4715430473512114
    rise: 0.3299021706044463
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-15
  object:
    shape: octagonal_prism
    mass: 0.08837815271654206
  grasp_force: 1.8598710389823698
  sensor_noise: 1.478347894440033
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.01667274311385913
    onset: 0.5
    duration: 1.4642494941137627
    rise: 0.40712810655387544
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-16
  object:
    shape: octagonal_prism
    mass: 0.08036114010258927
  grasp_force: 2.2796473204523657
  sensor_noise: 0.554582228070988
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.01569541335755775
    onset: 0.5
    duration: 1.5660337704304725
    rise: 0.4796391122176887
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-17
  object:
    shape: octagonal_prism
    mass: 0.09018996003515199
  grasp_force: 1.931445499297147
  sensor_noise: 1.7171891477523513
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.03582552342744195
    onset: 0.5
    duration: 1.556442051888288
    rise: 0.4106460366070208
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-18
  object:
    shape: octagonal_prism
    mass: 0.049636196960148954
  grasp_force: 1.9628408511890445
  sensor_noise: 1.9148962014782325
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.036143120418969034
    onset: 0.5
    duration: 0.8629862205053825
    rise: 0.2606743156661131
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-19
  object:
    shape: octagonal_prism
    mass: 0.09371000409364363
  grasp_force: 1.8066037575674956
  sensor_noise: 1.117925864702815
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.01022719399476171
    onset: 0.5
    duration: 1.6181288009061863
    rise: 0.5455149962968605
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-20
  object:
    shape: octagonal_prism
    mass: 0.0457111951164305
  grasp_force: 2.08428167168862
  sensor_noise: 1.0640605327641026
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.028769013722238765
    onset: 0.5
    duration: 1.2601883749486147
    rise: 0.546087172228623
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-21
  object:
    shape: octagonal_prism
    mass: 0.05024983892709376
  grasp_force: 1.9377243127938442
  sensor_noise: 1.142471454683255
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.024762775759078412
    onset: 0.5
    duration: 1.1140819523983296
    rise: 0.32672949930213646
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-22
  object:
    shape: octagonal_prism
    mass: 0.04594767683558348
  grasp_force: 2.166004558922344
  sensor_noise: 1.4450973365487492
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.012946258983049727
    onset: 0.5
    duration: 1.2341267956477315
    rise: 0.44915824078853234
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-23
  object:
    shape: octagonal_prism
    mass: 0.047322553512148355
  grasp_force: 2.1409195695755594
  sensor_noise: 0.6146739360509093
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.01279613038399031
    onset: 0.5
    duration: 1.3969070934278593
    rise: 0.36022899195601493
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-24
  object:
    shape: octagonal_prism
    mass: 0.052809041008771214
  grasp_force: 2.015493380233522
  sensor_noise: 0.8938325365095349
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.025623717152573597
    onset: 0.5
    duration: 1.0294889270710326
    rise: 0.4076019172894837
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-25
  object:
    shape: octagonal_prism
    mass: 0.0711828486716227
  grasp_force: 1.8910847522195482
  sensor_noise: 0.8346596458687395
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.027634871894197964
    onset: 0.5
    duration: 1.0402176274567285
    rise: 0.21573578440629368
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-26
  object:
    shape: octagonal_prism
    mass: 0.07301227487670141
  grasp_force: 1.837875306931848
  sensor_noise: 0.7633209660433695
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.016457473714077235
    onset: 0.5
    duration: 1.2254531234897565
    rise: 0.30901875884484886
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-27
  object:
    shape: octagonal_prism
    mass: 0.044258441945380415
  grasp_force: 2.258501417453471
  sensor_noise: 1.8972417550646206
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.03691224587099301
    onset: 0.5
    duration: 1.582552903023712
    rise: 0.48660665238602957
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-28
  object:
    shape: octagonal_prism
    mass: 0.07018457490924461
  grasp_force: 2.0954042782238025
  sensor_noise: 0.8788810321821503
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.029509941382174228
    onset: 0.5
    duration: 1.1158940919134124
    rise: 0.38321265515639735
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-29
  object:
    shape: octagonal_prism
    mass: 0.09597439991927226
  grasp_force: 1.9444475664018248
  sensor_noise: 1.9060989813702272
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.029156100599013003
    onset: 0.5
    duration: 1.4234576379080275
    rise: 0.3245668795828078
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-30
  object:
    shape: octagonal_prism
    mass: 0.06530413536592906
  grasp_force: 2.1403675286649677
  sensor_noise: 0.7387696988181949
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.01720903263293084
    onset: 0.5
    duration: 1.2678289633260504
    rise: 0.4979730091708235
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-31
  object:
    shape: octagonal_prism
    mass: 0.08030285581634504
  grasp_force: 1.9796313535994097
  sensor_noise: 1.2529510219799382
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.014458265662432412
    onset: 0.5
    duration: 1.3680312018897747
    rise: 0.5062378032421337
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-32
  object:
    shape: octagonal_prism
    mass: 0.061135288201851455
  grasp_force: 2.1654440125891004
  sensor_noise: 1.507478542728788
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.018064196962820724
    onset: 0.5
    duration: 1.2047937547419272
    rise: 0.42418145032475785
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-33
  object:
    shape: octagonal_prism
    mass: 0.04271909271063795
  grasp_force: 1.9550097653352516
  sensor_noise: 1.1619742945794393
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.03460574227337641
    onset: 0.5
    duration: 1.14997567250048
    rise: 0.23583304599138508
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-34
  object:
    shape: octagonal_prism
    mass: 0.08103727087504174
  grasp_force: 1.8553410726775637
  sensor_noise: 1.6583047992259319
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.017126299601737116
    onset: 0.5
    duration: 1.2782060114772826
    rise: 0.31617703779691103
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-35
  object:
    shape: octagonal_prism
    mass: 0.07175639214252011
  grasp_force: 1.9571421464497587
  sensor_noise: 1.5628206099026372
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.03335835454686845
    onset: 0.5
    duration: 1.6133446429835712
    rise: 0.48339315713032804
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-36
  object:
    shape: octagonal_prism
    mass: 0.09624378382532033
  grasp_force: 1.7146557368400333
  sensor_noise: 1.7323829041967942
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.030665911515002614
    onset: 0.5
    duration: 1.1073083614906238
    rise: 0.3385428062104344
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-37
  object:
    shape: octagonal_prism
    mass: 0.04459148768065298
  grasp_force: 1.9609037686061388
  sensor_noise: 0.5238314188232458
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.03756694687179785
    onset: 0.5
    duration: 1.3968345939673474
    rise: 0.2537585764100433
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-38
  object:
    shape: octagonal_prism
    mass: 0.08481535040376821
  grasp_force: 1.7363293107081852
  sensor_noise: 0.9113031989259672
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.03701733589444054
    onset: 0.5
    duration: 1.4627158903283566
    rise: 0.45477767256795004
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-39
  object:
    shape: octagonal_prism
    mass: 0.0402488012742204
  grasp_force: 2.0397235227480977
  sensor_noise: 1.3888503920546638
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.023305797486887894
    onset: 0.5
    duration: 1.4812019290409961
    rise: 0.49670934696087293
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-40
  object:
    shape: octagonal_prism
    mass: 0.07764579854660833
  grasp_force: 1.8629866417347596
  sensor_noise: 1.6294587260326576
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.01188944549350263
    onset: 0.5
    duration: 1.5177915295914153
    rise: 0.33122082277577486
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-41
  object:
    shape: octagonal_prism
    mass: 0.0942192663660231
  grasp_force: 1.8489921823857989
  sensor_noise: 1.8353455025239553
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.02855731015259711
    onset: 0.5
    duration: 1.6216198832803776
    rise: 0.44589444413370755
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-42
  object:
    shape: octagonal_prism
    mass: 0.060345963897488517
  grasp_force: 2.0318572140643285
  sensor_noise: 1.9727349379849504
  perturbations:
  - kind: torque
    axis: yaw
    magnitude: 0.030504289844084688
    onset: 0.5
    duration: 1.4651348901136085
    rise: 0.300885589026303
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-43
  object:
    shape: octagonal_prism
    mass: 0.07133807406934653
  grasp_force: 2.075324607512591
  sensor_noise: 0.9526227707624852
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.03191819096111526
    onset: 0.5
    duration: 1.4127535851891713
    rise: 0.36682047531394296
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-44
  object:
    shape: octagonal_prism
    mass: 0.07367766219744806
  grasp_force: 2.0017311388303205
  sensor_noise: 1.5094727271595778
  perturbations:
  - kind: torque
    axis: roll
    magnitude: 0.010727233582653152
    onset: 0.5
    duration: 1.1541401525545958
    rise: 0.37269400627639654
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-45
  object:
    shape: octagonal_prism
    mass: 0.0883264152907727
  grasp_force: 2.131349852872217
  sensor_noise: 0.8903761966853061
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.038233918173573155
    onset: 0.5
    duration: 1.2792499762678025
    rise: 0.28646120224409694
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-46
  object:
    shape: octagonal_prism
    mass: 0.05570168000951156
  grasp_force: 1.701768821004963
  sensor_noise: 1.0300204933530752
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.02025482905409352
    onset: 0.5
    duration: 1.5123448873029972
    rise: 0.5502752676191985
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-twist-47
  object:
    shape: octagonal_prism
    mass: 0.09457576280264139
  grasp_force: 2.243166859565611
  sensor_noise: 1.7793240263214536
  perturbations:
  - kind: torque
    axis: -pitch
    magnitude: 0.028076082378435514
    onset: 0.5
    duration: 1.4867535959880422
    rise: 0.4572742324913097
    off_axis_deg: 0.0
    tremor: 0.0
  label: twist
- name: octagonal_prism-bump-0
  object:
    shape: octagonal_prism
    mass: 0.06456847288284108
  grasp_force: 2.149851784911081
  sensor_noise: 0.535700166217634
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 8.020326966908957
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-1
  object:
    shape: octagonal_prism
    mass: 0.040698672644398505
  grasp_force: 2.125728414118489
  sensor_noise: 1.3688576916520367
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 7.313572507588544
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-2
  object:
    shape: octagonal_prism
    mass: 0.07896581818094264
  grasp_force: 1.7744086624121476
  sensor_noise: 0.5602568643885988
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 3.566885420814525
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-3
  object:
    shape: octagonal_prism
    mass: 0.052979226336659274
  grasp_force: 2.1345637079482835
  sensor_noise: 1.0005164707990715
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 7.0187449477440325
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-4
  object:
    shape: octagonal_prism
    mass: 0.05540366728026799
  grasp_force: 2.2208978093631204
  sensor_noise: 0.6046478294091073
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 6.80301093998318
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-5
  object:
    shape: octagonal_prism
    mass: 0.08688907931992293
  grasp_force: 2.2280867882513724
  sensor_noise: 1.6130927339497767
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 3.7918044985560075
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-6
  object:
    shape: octagonal_prism
    mass: 0.08589919140578994
  grasp_force: 1.9861327493582774
  sensor_noise: 0.8888445735459942
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 8.593959448067013
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-7
  object:
    shape: octagonal_prism
    mass: 0.06918665607314475
  grasp_force: 2.2015170907083177
  sensor_noise: 1.7343853069728643
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 8.40587831956789
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-8
  object:
    shape: octagonal_prism
    mass: 0.08090807899770022
  grasp_force: 2.042402556231872
  sensor_noise: 1.2567375499104443
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 5.688215454122875
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-9
  object:
    shape: octagonal_prism
    mass: 0.05834505558401489
  grasp_force: 1.8102527548048999
  sensor_noise: 0.6583172418734784
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 3.8506973243415135
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-10
  object:
    shape: octagonal_prism
    mass: 0.09429636206967448
  grasp_force: 2.24356624103649
  sensor_noise: 1.218632919757012
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 8.75293566694478
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-11
  object:
    shape: octagonal_prism
    mass: 0.06820998003936002
  grasp_force: 2.2659880585222796
  sensor_noise: 0.9981793800651039
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 7.122624800739608
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-12
  object:
    shape: octagonal_prism
    mass: 0.09772875535363379
  grasp_force: 1.839971322846413
  sensor_noise: 1.7509166720201514
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 5.582769577139233
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-13
  object:
    shape: octagonal_prism
    mass: 0.09027665666058128
  grasp_force: 1.8847883327910688
  sensor_noise: 1.0971903654985833
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 6.114175735130633
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-14
  object:
    shape: octagonal_prism
    mass: 0.0563416937008351
  grasp_force: 1.7100418143899634
  sensor_noise: 1.970261535170388
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 6.260536264273481
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-15
  object:
    shape: octagonal_prism
    mass: 0.07468092539617442
  grasp_force: 2.0040311965254087
  sensor_noise: 1.127065325018796
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 3.2121445004862905
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-16
  object:
    shape: octagonal_prism
    mass: 0.07933711700781357
  grasp_force: 1.7358335276647026
  sensor_noise: 1.0185281514468079
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 6.253088607260471
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-17
  object:
    shape: octagonal_prism
    mass: 0.09813430364261844
  grasp_force: 1.8344893276071692
  sensor_noise: 1.2413657769007902
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 6.554720042818704
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-18
  object:
    shape: octagonal_prism
    mass: 0.09881116067938339
  grasp_force: 2.190898109628236
  sensor_noise: 1.3081705723195485
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 9.806055261694006
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-19
  object:
    shape: octagonal_prism
    mass: 0.09980340391718065
  grasp_force: 2.2259494379578966
  sensor_noise: 1.6951343615291872
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 8.786310079018214
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-20
  object:
    shape: octagonal_prism
    mass: 0.09898262147140735
  grasp_force: 2.1737422547365974
  sensor_noise: 0.6130031405409464
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 9.321662172468727
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-21
  object:
    shape: octagonal_prism
    mass: 0.09109097412450096
  grasp_force: 2.049119483049167
  sensor_noise: 1.7505463823167324
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 9.596487842069612
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-22
  object:
    shape: octagonal_prism
    mass: 0.07296458803505507
  grasp_force: 2.191410927121978
  sensor_noise: 1.2260534522337465
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 5.769890064051799
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-23
  object:
    shape: octagonal_prism
    mass: 0.05403773518181147
  grasp_force: 1.778553859280306
  sensor_noise: 1.934296695842251
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 4.40879116883791
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-24
  object:
    shape: octagonal_prism
    mass: 0.09342513891632435
  grasp_force: 1.812520579731999
  sensor_noise: 0.7464346770767356
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 8.528984215311034
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-25
  object:
    shape: octagonal_prism
    mass: 0.053286320390517526
  grasp_force: 1.7336541598063695
  sensor_noise: 1.8967485145634853
  perturbations:
  - kind: impulse
    direction: up
    magnitude: 9.686438637328436
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-26
  object:
    shape: octagonal_prism
    mass: 0.06510088696980688
  grasp_force: 1.9894212772151372
  sensor_noise: 1.5595376594755397
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 7.517195700577894
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-27
  object:
    shape: octagonal_prism
    mass: 0.07844226040937965
  grasp_force: 2.0193610747194564
  sensor_noise: 0.9486629055744085
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 4.544155249820287
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-28
  object:
    shape: octagonal_prism
    mass: 0.08732365460877495
  grasp_force: 2.06858803585188
  sensor_noise: 1.5308162352732912
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 9.925610075611127
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-29
  object:
    shape: octagonal_prism
    mass: 0.07768963729444271
  grasp_force: 1.7005127488510001
  sensor_noise: 1.4351176456601071
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 4.267005334344999
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-30
  object:
    shape: octagonal_prism
    mass: 0.05924558500658918
  grasp_force: 1.944928711404808
  sensor_noise: 0.5606818436050265
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 6.285315265640585
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-31
  object:
    shape: octagonal_prism
    mass: 0.08334165180966191
  grasp_force: 2.0106870942833885
  sensor_noise: 0.7714074540103071
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 3.345517003765967
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-32
  object:
    shape: octagonal_prism
    mass: 0.07662338952764826
  grasp_force: 2.0634788668448834
  sensor_noise: 0.7582242676964512
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 8.12489997894173
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-33
  object:
    shape: octagonal_prism
    mass: 0.09906751228409692
  grasp_force: 2.222620597935718
  sensor_noise: 0.6540521281391586
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 3.467453166940625
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-34
  object:
    shape: octagonal_prism
    mass: 0.0574202163593144
  grasp_force: 2.1863412645271243
  sensor_noise: 1.8622699841163055
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 4.468141273829087
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-35
  object:
    shape: octagonal_prism
    mass: 0.07181917279487068
  grasp_force: 1.823844882342354
  sensor_noise: 1.1728224138142127
  perturbations:
  - kind: impulse
    direction: right
    magnitude: 8.308941486296703
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-36
  object:
    shape: octagonal_prism
    mass: 0.09101070787837984
  grasp_force: 1.965920836990954
  sensor_noise: 1.3650018921969727
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 9.634504651094957
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-37
  object:
    shape: octagonal_prism
    mass: 0.0572891305669444
  grasp_force: 2.1446968984993
  sensor_noise: 1.5612544266953539
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 6.373254590605244
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-38
  object:
    shape: octagonal_prism
    mass: 0.046812133181522754
  grasp_force: 2.1454840569571525
  sensor_noise: 1.8325391045436275
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 5.7655408007452085
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-39
  object:
    shape: octagonal_prism
    mass: 0.09499869893097053
  grasp_force: 1.883142812861351
  sensor_noise: 1.97970528832607
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 9.246647502778139
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-40
  object:
    shape: octagonal_prism
    mass: 0.06504554651061802
  grasp_force: 1.7025807917254385
  sensor_noise: 1.2955384838888526
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 6.468366224065597
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-41
  object:
    shape: octagonal_prism
    mass: 0.07875312134102078
  grasp_force: 2.211840586413486
  sensor_noise: 0.511429614570479
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 5.448735255423137
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-42
  object:
    shape: octagonal_prism
    mass: 0.06242847808639518
  grasp_force: 2.0541877447120784
  sensor_noise: 0.9262104629028247
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 7.279340901352819
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-43
  object:
    shape: octagonal_prism
    mass: 0.06581156374163008
  grasp_force: 1.9779144242969746
  sensor_noise: 0.5229551921527953
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 4.334167858339249
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-44
  object:
    shape: octagonal_prism
    mass: 0.09881194846058756
  grasp_force: 1.8943768178388263
  sensor_noise: 1.0153941636303347
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 7.935003340673263
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-45
  object:
    shape: octagonal_prism
    mass: 0.09681649137334702
  grasp_force: 1.7764345653154348
  sensor_noise: 1.3797756318328438
  perturbations:
  - kind: impulse
    direction: down
    magnitude: 5.363832343424355
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-46
  object:
    shape: octagonal_prism
    mass: 0.045371127276286394
  grasp_force: 1.9095239178896861
  sensor_noise: 1.479501428382136
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 7.145274294354765
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-bump-47
  object:
    shape: octagonal_prism
    mass: 0.09472655726556839
  grasp_force: 1.9191997207224818
  sensor_noise: 1.5521817397601634
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 8.431545218598094
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  label: bump
- name: octagonal_prism-sequence-front-up
  object:
    shape: octagonal_prism
    mass: 0.09027256946975157
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: front
    magnitude: 4.832716877045307
    onset: 0.5
    duration: 1.454533789360773
    rise: 0.4953101388014655
    off_axis_deg: 15.386256988440381
    tremor: 0.07945771885622477
  - kind: pull
    direction: up
    magnitude: 3.564900524120525
    onset: 2.754533789360773
    duration: 1.504189216586196
    rise: 0.34202667073190507
    off_axis_deg: 7.648019222232911
    tremor: 0.04066737374219234
  - kind: pull
    direction: back
    magnitude: 3.7147464019525986
    onset: 5.058723005946969
    duration: 1.9269575498608156
    rise: 0.4675840791584409
    off_axis_deg: 7.741985365558975
    tremor: 0.00028672096149907845
  label: sequence
- name: octagonal_prism-sequence-front-down
  object:
    shape: octagonal_prism
    mass: 0.062014643226136534
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: front
    magnitude: 2.6257632991778457
    onset: 0.5
    duration: 1.436559561838199
    rise: 0.6090835173752138
    off_axis_deg: 18.597633126419154
    tremor: 0.04899827935531663
  - kind: pull
    direction: down
    magnitude: 3.970150300405676
    onset: 2.736559561838199
    duration: 1.7123484310861552
    rise: 0.5195529783135906
    off_axis_deg: 18.69925748117245
    tremor: 0.06625109551068156
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 5.248907992924354
    duration: 1.7284943935948065
    rise: 0.3102060725531496
    off_axis_deg: 18.4863831186435
    tremor: 0.044186828468368126
  label: sequence
- name: octagonal_prism-sequence-front-twist
  object:
    shape: octagonal_prism
    mass: 0.07662173797904835
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: front
    magnitude: 3.9561584086547614
    onset: 0.5
    duration: 2.0682210716639955
    rise: 0.6520577089017942
    off_axis_deg: 19.14057177814427
    tremor: 0.05594956693802286
  - kind: torque
    axis: pitch
    magnitude: 0.03022617503538748
    onset: 3.3682210716639958
    duration: 1.2331182695833998
    rise: 0.35406889604126024
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.798866660796407
    onset: 5.401339341247396
    duration: 1.0802006700348696
    rise: 0.2785266371013352
    off_axis_deg: 19.579412213112782
    tremor: 0.07734481295111578
  label: sequence
- name: octagonal_prism-sequence-front-bump
  object:
    shape: octagonal_prism
    mass: 0.05537352045243519
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: front
    magnitude: 1.5592685515442883
    onset: 0.5
    duration: 1.8659709183375062
    rise: 0.47914902931927356
    off_axis_deg: 16.03518802404376
    tremor: 0.004299193999709434
  - kind: impulse
    direction: down
    magnitude: 8.088768494938911
    onset: 3.165970918337506
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.029564583461573
    onset: 3.9859709183375065
    duration: 1.2750899241361209
    rise: 0.23005649704235187
    off_axis_deg: 7.130933231793646
    tremor: 0.0582068075186052
  label: sequence
- name: octagonal_prism-sequence-up-front
  object:
    shape: octagonal_prism
    mass: 0.08318634367007277
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.1341083902092648
    onset: 0.5
    duration: 1.6085893917335665
    rise: 0.26258010473364224
    off_axis_deg: 14.63844958916345
    tremor: 0.021436230988830865
  - kind: pull
    direction: front
    magnitude: 3.663012979101012
    onset: 2.9085893917335666
    duration: 1.2560295417958482
    rise: 0.41306931239605416
    off_axis_deg: 16.375410929297043
    tremor: 0.04400411457365937
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.964618933529414
    duration: 1.8865621388811942
    rise: 0.4646683101082894
    off_axis_deg: 2.0692218276236662
    tremor: 0.06482158570746249
  label: sequence
- name: octagonal_prism-sequence-up-down
  object:
    shape: octagonal_prism
    mass: 0.07668580553981269
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: up
    magnitude: 2.584463435718495
    onset: 0.5
    duration: 1.753671848439357
    rise: 0.6190881053370187
    off_axis_deg: 14.603886960183628
    tremor: 0.06434200375493243
  - kind: pull
    direction: down
    magnitude: 4.5925876167484
    onset: 3.0536718484393566
    duration: 1.4101492839184422
    rise: 0.2792165403526318
    off_axis_deg: 12.38115862532881
    tremor: 0.05584770271043124
  - kind: pull
    direction: back
    magnitude: 2.1697785210390412
    onset: 5.263821132357799
    duration: 1.7345348136296326
    rise: 0.5307570830219819
    off_axis_deg: 8.708379010773806
    tremor: 0.03454733787896685
  label: sequence
- name: octagonal_prism-sequence-up-twist
  object:
    shape: octagonal_prism
    mass: 0.059754198373323256
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: up
    magnitude: 1.6507049147371968
    onset: 0.5
    duration: 1.604382462658497
    rise: 0.7420875673287783
    off_axis_deg: 8.511061528332515
    tremor: 0.03581051474251092
  - kind: torque
    axis: pitch
    magnitude: 0.025095254793020043
    onset: 2.9043824626584973
    duration: 1.2109653523198638
    rise: 0.3603985249721221
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.9664817110087305
    onset: 4.915347814978361
    duration: 1.682228878141928
    rise: 0.23357632814605733
    off_axis_deg: 9.43459016771798
    tremor: 0.057155920366695485
  label: sequence
- name: octagonal_prism-sequence-up-bump
  object:
    shape: octagonal_prism
    mass: 0.0957593399083187
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: up
    magnitude: 4.782952171239067
    onset: 0.5
    duration: 1.4972525115601074
    rise: 0.2021787436625224
    off_axis_deg: 2.7137055712195846
    tremor: 0.07730003434169878
  - kind: impulse
    direction: left
    magnitude: 9.046062315372627
    onset: 2.7972525115601075
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 3.5839985109433075
    onset: 3.6172525115601077
    duration: 1.6432023552298238
    rise: 0.3005010251725447
    off_axis_deg: 7.332352964053008
    tremor: 0.03289073288734435
  label: sequence
- name: octagonal_prism-sequence-down-front
  object:
    shape: octagonal_prism
    mass: 0.08891750453258018
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: down
    magnitude: 4.293310839931164
    onset: 0.5
    duration: 2.0435096700707223
    rise: 0.5747164401698686
    off_axis_deg: 15.627459288641996
    tremor: 0.04591682066129175
  - kind: pull
    direction: front
    magnitude: 4.373461708714428
    onset: 3.3435096700707225
    duration: 1.431922946765348
    rise: 0.4587741295261636
    off_axis_deg: 0.1873683230361567
    tremor: 0.07146060025204203
  - kind: pull
    direction: back
    magnitude: 4.881940563495007
    onset: 5.57543261683607
    duration: 1.0692933074898459
    rise: 0.2204622606479853
    off_axis_deg: 0.14774632450249792
    tremor: 0.013788744313379918
  label: sequence
- name: octagonal_prism-sequence-down-up
  object:
    shape: octagonal_prism
    mass: 0.08293468312904695
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: down
    magnitude: 1.3263212474338721
    onset: 0.5
    duration: 1.9775246798432102
    rise: 0.6579497176056675
    off_axis_deg: 4.717630018755599
    tremor: 0.06509217609931241
  - kind: pull
    direction: up
    magnitude: 2.2496984799193416
    onset: 3.27752467984321
    duration: 1.1533658553576527
    rise: 0.3097968714566987
    off_axis_deg: 19.033529061536427
    tremor: 0.006413674837409573
  - kind: pull
    direction: back
    magnitude: 4.073425967371991
    onset: 5.230890535200863
    duration: 1.721439184419991
    rise: 0.6162651771988202
    off_axis_deg: 14.617531847155746
    tremor: 0.05738703698848797
  label: sequence
- name: octagonal_prism-sequence-down-twist
  object:
    shape: octagonal_prism
    mass: 0.04143758262458406
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.702945766790235
    onset: 0.5
    duration: 1.3478109359213588
    rise: 0.410524217276727
    off_axis_deg: 5.504492329259083
    tremor: 0.02219193533979805
  - kind: torque
    axis: -roll
    magnitude: 0.024007573238079095
    onset: 2.647810935921359
    duration: 1.6604635563986867
    rise: 0.48462014501146405
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.172493868481048
    onset: 5.108274492320045
    duration: 1.7853231482126282
    rise: 0.5000348054609145
    off_axis_deg: 7.241688018954915
    tremor: 0.029409843410086244
  label: sequence
- name: octagonal_prism-sequence-down-bump
  object:
    shape: octagonal_prism
    mass: 0.05696739998038214
  sensor_noise: 1.0
  perturbations:
  - kind: pull
    direction: down
    magnitude: 2.667153452802964
    onset: 0.5
    duration: 1.4728471875092253
    rise: 0.5652218829515234
    off_axis_deg: 1.281073639037802
    tremor: 0.07542646918635205
  - kind: impulse
    direction: front
    magnitude: 3.6578661500069507
    onset: 2.7728471875092255
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.961523479061519
    onset: 3.592847187509226
    duration: 1.7785626719405534
    rise: 0.30408409495618116
    off_axis_deg: 18.609797955035372
    tremor: 0.03448702212778976
  label: sequence
- name: octagonal_prism-sequence-twist-front
  object:
    shape: octagonal_prism
    mass: 0.05282369193320445
  sensor_noise: 1.0
  perturbations:
  - kind: torque
    axis: -yaw
    magnitude: 0.027188625283433618
    onset: 0.5
    duration: 1.3872672238743537
    rise: 0.5944611006317847
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 4.056215116300931
    onset: 2.687267223874354
    duration: 1.4934766376406232
    rise: 0.631127941870672
    off_axis_deg: 12.08728692971105
    tremor: 0.07917171976465312
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.980743861514977
    duration: 1.811619176827195
    rise: 0.5018467537185791
    off_axis_deg: 11.860768649737913
    tremor: 0.019159579115800778
  label: sequence
- name: octagonal_prism-sequence-twist-up
  object:
    shape: octagonal_prism
    mass: 0.0720168055340212
  sensor_noise: 1.0
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.017191264985450996
    onset: 0.5
    duration: 1.4501910505959414
    rise: 0.3635822478755476
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 2.333130369921244
    onset: 2.7501910505959417
    duration: 1.2848102153522483
    rise: 0.20578812222853093
    off_axis_deg: 11.86049628733735
    tremor: 0.07154865324284641
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 4.83500126594819
    duration: 2.0260233003477284
    rise: 0.6550865871084934
    off_axis_deg: 12.629002018201225
    tremor: 0.07453272898863678
  label: sequence
- name: octagonal_prism-sequence-twist-down
  object:
    shape: octagonal_prism
    mass: 0.05979229179563303
  sensor_noise: 1.0
  perturbations:
  - kind: torque
    axis: pitch
    magnitude: 0.03834287853630985
    onset: 0.5
    duration: 0.9165870997312571
    rise: 0.2872541152701944
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 3.957236954355587
    onset: 2.216587099731257
    duration: 1.7650716675798128
    rise: 0.2783124624164206
    off_axis_deg: 0.0670970489062106
    tremor: 0.04966688063643376
  - kind: pull
    direction: back
    magnitude: 3.358598558572368
    onset: 4.78165876731107
    duration: 1.8607023889977528
    rise: 0.6902741455009707
    off_axis_deg: 14.980784197099792
    tremor: 0.019336973404133106
  label: sequence
- name: octagonal_prism-sequence-twist-bump
  object:
    shape: octagonal_prism
    mass: 0.07053918811910354
  sensor_noise: 1.0
  perturbations:
  - kind: torque
    axis: -roll
    magnitude: 0.02358866136439615
    onset: 0.5
    duration: 1.2673384867216066
    rise: 0.5230927622505248
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: impulse
    direction: back
    magnitude: 3.176203047890055
    onset: 2.5673384867216065
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.3873384867216068
    duration: 1.7998469697248036
    rise: 0.44687655250506875
    off_axis_deg: 8.64653319305943
    tremor: 0.05920252444627615
  label: sequence
- name: octagonal_prism-sequence-bump-front
  object:
    shape: octagonal_prism
    mass: 0.04727110166884859
  sensor_noise: 1.0
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 6.042978905226086
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: front
    magnitude: 2.227491639927591
    onset: 1.32
    duration: 2.0393435481043665
    rise: 0.738992413100505
    off_axis_deg: 12.068603330670316
    tremor: 0.045877637976797545
  - kind: pull
    direction: back
    magnitude: 2.041867696750423
    onset: 4.159343548104366
    duration: 1.4201914460538543
    rise: 0.4251141493051608
    off_axis_deg: 0.4683014464602109
    tremor: 0.06542060929361233
  label: sequence
- name: octagonal_prism-sequence-bump-up
  object:
    shape: octagonal_prism
    mass: 0.09489162289320636
  sensor_noise: 1.0
  perturbations:
  - kind: impulse
    direction: front
    magnitude: 9.899210932246541
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: up
    magnitude: 2.4547842135772697
    onset: 1.32
    duration: 1.1270402187846256
    rise: 0.2094315995961481
    off_axis_deg: 8.04374923715727
    tremor: 0.02330592057577882
  - kind: pull
    direction: back
    magnitude: 2.0
    onset: 3.2470402187846252
    duration: 1.2124049401864956
    rise: 0.29327072376600205
    off_axis_deg: 15.250952596507716
    tremor: 0.06037768423224863
  label: sequence
- name: octagonal_prism-sequence-bump-down
  object:
    shape: octagonal_prism
    mass: 0.07668041936129538
  sensor_noise: 1.0
  perturbations:
  - kind: impulse
    direction: left
    magnitude: 3.056443555714029
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: down
    magnitude: 2.9542847534874626
    onset: 1.32
    duration: 1.591975442747964
    rise: 0.574097058485818
    off_axis_deg: 14.600889182012459
    tremor: 0.042640439314728794
  - kind: pull
    direction: back
    magnitude: 3.348917899759974
    onset: 3.7119754427479643
    duration: 1.6186723172311772
    rise: 0.32658972132200037
    off_axis_deg: 19.045811933610675
    tremor: 0.030672542831106295
  label: sequence
- name: octagonal_prism-sequence-bump-twist
  object:
    shape: octagonal_prism
    mass: 0.061142624286190876
  sensor_noise: 1.0
  perturbations:
  - kind: impulse
    direction: back
    magnitude: 8.701596071175679
    onset: 0.5
    duration: 0.02
    rise: 0.0
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: torque
    axis: yaw
    magnitude: 0.015615817568965205
    onset: 1.32
    duration: 0.9544417987169209
    rise: 0.3070732240436044
    off_axis_deg: 0.0
    tremor: 0.0
  - kind: pull
    direction: back
    magnitude: 4.118383597708645
    onset: 3.0744417987169212
    duration: 1.4738629563535004
    rise: 0.5238949686700597
    off_axis_deg: 0.6896839274891731
    tremor: 0.018896452376031922
  label: sequence
