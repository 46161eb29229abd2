// Light rig for POV-Ray 3.7, written by lightrig 0.1.0.
// Use with finish { diffuse 1 ambient 0 }: light colours are E/pi.
#ifndef (LightRig_8dc03deaa7344d4f)
#declare LightRig_8dc03deaa7344d4f = 1;
#local LightRig_Version = version;
#version 3.7;

#declare LightRig_Source = "samples/sunrise.exr";
// Lights stand LightRig_Distance units out and are shadowed only by what is nearer:
// for a larger scene, #declare LightRig_Distance = (more than its size); before the #include.
#ifndef (LightRig_Distance) #local LightRig_Distance = 1000; #end
// To turn the rig, lights and sky together: #declare LightRig_Transform = transform { rotate y * 30 }
// before the #include.
#ifndef (LightRig_Transform) #local LightRig_Transform = transform { } #end
#declare LightRig_Lights = 64;

// light-000
light_source {
  <0.8009619108903687, 0.13761990157993004, -0.5826841168180058> * LightRig_Distance
  color rgb <0.38934182251944033, 0.39959765305950945, 0.2786168040898531>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-001
light_source {
  <0.8038210913171568, 0.143694803075859, -0.5772551054106712> * LightRig_Distance
  color rgb <0.37913518046187417, 0.37913518046187417, 0.3112020500287656>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-002
light_source {
  <0.8045221155170698, 0.13761990160772294, -0.5777585380809349> * LightRig_Distance
  color rgb <0.3667410007647237, 0.36047354710069685, 0.3635123125135583>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-003
light_source {
  <0.8002639888863677, 0.14369480309464264, -0.5821763922174029> * LightRig_Distance
  color rgb <0.3857766918473165, 0.3726834310658439, 0.1340635663563971>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-004
light_source {
  <0.8023217907049129, 0.15582167392635543, -0.5761938476718146> * LightRig_Distance
  color rgb <0.1111934027504831, 0.08514667891745473, 0.03520833989736447>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-005
light_source {
  <0.7937329824771859, 0.13763349621072302, -0.5924904836777413> * LightRig_Distance
  color rgb <0.11091835055821943, 0.07810904075579765, 0.027795006521332103>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-006
light_source {
  <0.8073797539117843, 0.1232835052439538, -0.57700876103237> * LightRig_Distance
  color rgb <0.08581020504185131, 0.055809165880042644, 0.016280089539169252>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-007
light_source {
  <0.868554211380752, 0.07927341906330455, -0.48921294639734736> * LightRig_Distance
  color rgb <0.04227865050491985, 0.03487819854164101, 0.018235652867385488>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-008
light_source {
  <0.7301140381473841, 0.07407930549493047, -0.6792979815938723> * LightRig_Distance
  color rgb <0.04057251549605324, 0.03388036468498546, 0.017742473644250883>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-009
light_source {
  <0.704610370980437, 0.21229294256060594, -0.6770937391866582> * LightRig_Distance
  color rgb <0.029958142337284725, 0.03287509356608216, 0.02513402736839704>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-010
light_source {
  <0.8479310559278619, 0.24579296611605952, -0.4696794036371308> * LightRig_Distance
  color rgb <0.028740563461138766, 0.03181507333236767, 0.025411426629847432>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-011
light_source {
  <0.6023033482866635, 0.09010508230375448, -0.7931656515417871> * LightRig_Distance
  color rgb <0.034702056037324014, 0.030690191713309126, 0.01792623495760903>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-012
light_source {
  <0.8212678185462016, -0.016667668972564196, -0.5702993591363963> * LightRig_Distance
  color rgb <0.04292982325653751, 0.028513237717682917, 0.010444196337118917>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-013
light_source {
  <0.43262198152935316, 0.17162789490780625, -0.8850887451477004> * LightRig_Distance
  color rgb <0.02662526620343892, 0.027700177702368527, 0.02197791673574409>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-014
light_source {
  <0.9158307547698968, 0.1808842625339913, -0.3585176595164247> * LightRig_Distance
  color rgb <0.026685030300592303, 0.02728853447417041, 0.019733564032828842>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-015
light_source {
  <0.7432263907388507, 0.33538701379531205, -0.5789042089039984> * LightRig_Distance
  color rgb <0.02260591132460261, 0.027026920273684626, 0.02464272873442463>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-016
light_source {
  <0.912260147575622, 0.3418504028437062, -0.2256539944714033> * LightRig_Distance
  color rgb <0.020553514806896236, 0.024812664010053234, 0.024851206604228886>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-017
light_source {
  <0.8046182247993494, 0.4389698880099154, -0.3998686656157322> * LightRig_Distance
  color rgb <0.020197715857157544, 0.024738241579029183, 0.025450732326333683>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-018
light_source {
  <0.2120458175362079, 0.1458535650925274, -0.966314290909123> * LightRig_Distance
  color rgb <0.02306561518780745, 0.02423816486525328, 0.020648289922763626>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-019
light_source {
  <0.98541029658813, 0.16185706183835585, -0.05261975780206877> * LightRig_Distance
  color rgb <0.02209522240680569, 0.022790199937007143, 0.01841006283552303>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-020
light_source {
  <0.6330157549296589, 0.5147595095188727, -0.5781986694646779> * LightRig_Distance
  color rgb <0.01729960595888577, 0.022373520323224396, 0.025325402153041136>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-021
light_source {
  <-0.07005989749838293, 0.26270727485247514, -0.9623286852744761> * LightRig_Distance
  color rgb <0.01668913650847139, 0.02211307770206727, 0.027151444823126508>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-022
light_source {
  <0.5701318355643521, 0.2501775766889135, -0.7825349003067438> * LightRig_Distance
  color rgb <0.01918779878126559, 0.022051902028156718, 0.019152035761070663>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-023
light_source {
  <0.9021400443280209, 0.2454167450795091, 0.3548435735002339> * LightRig_Distance
  color rgb <0.016349823615631125, 0.021496021598423298, 0.025832626297446627>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-024
light_source {
  <0.5525406226211546, 0.3893457532617962, -0.736959120148758> * LightRig_Distance
  color rgb <0.01750705379810381, 0.021408967177330554, 0.02205987749027789>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-025
light_source {
  <0.9315725621644354, 0.3609555342831921, 0.04340119460019833> * LightRig_Distance
  color rgb <0.015207229004799842, 0.020257796828570346, 0.024160717135127678>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-026
light_source {
  <0.6430068763071937, 0.6797476604052011, -0.35282470887867345> * LightRig_Distance
  color rgb <0.014556792222239781, 0.019832863263791214, 0.026562382070937487>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-027
light_source {
  <0.2616703631674567, 0.37909469247884486, -0.8875899025868766> * LightRig_Distance
  color rgb <0.014706081067461413, 0.019669741803341797, 0.023904259833548172>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-028
light_source {
  <0.8066531422422987, 0.575172951307603, -0.13596611414145576> * LightRig_Distance
  color rgb <0.01433558013524553, 0.019155664775405548, 0.024764142146147788>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-029
light_source {
  <0.7363703803629447, -0.16760969789088223, -0.6554888649680168> * LightRig_Distance
  color rgb <0.02639356459785571, 0.017525317938482842, 0.005236697631382907>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-030
light_source {
  <-0.9710367993105763, 0.1756164998955041, -0.16200734350369525> * LightRig_Distance
  color rgb <0.014207821094625586, 0.018916954675621336, 0.025722360722632724>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-031
light_source {
  <-0.11988568008432086, 0.1437331903904823, 0.982327946100941> * LightRig_Distance
  color rgb <0.015303862367976278, 0.018789617436538605, 0.023355208305147347>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-032
light_source {
  <0.7667169417434049, 0.5987659173203349, 0.23156966014393607> * LightRig_Distance
  color rgb <0.012027498602749355, 0.018476701062266752, 0.029511395429113105>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-033
light_source {
  <0.29046363283312404, 0.33447977032405135, 0.8965233746229676> * LightRig_Distance
  color rgb <0.010693057141016971, 0.018349612896976897, 0.031392742369734876>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-034
light_source {
  <0.8983411295998622, -0.3122058259920572, -0.3090481145159453> * LightRig_Distance
  color rgb <0.023787950345158942, 0.01698206239249048, 0.0045430494070196085>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-035
light_source {
  <-0.42385823281296725, 0.19700315753745115, -0.88404409075393> * LightRig_Distance
  color rgb <0.013679071956551448, 0.01806509432825584, 0.02298957194542611>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-036
light_source {
  <-0.7671091228788537, 0.31962530314812837, 0.5562223109364661> * LightRig_Distance
  color rgb <0.009958104448802666, 0.01822111063356804, 0.03162561802498826>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-037
light_source {
  <0.3907142865843086, 0.5405667991813653, -0.7450703871995775> * LightRig_Distance
  color rgb <0.013477158266739718, 0.01803279572846646, 0.02259177731665025>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-038
light_source {
  <0.6962743748624799, 0.26872087031547265, 0.6655757573460422> * LightRig_Distance
  color rgb <0.01304146594070204, 0.01762054714909031, 0.024458269326486676>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-039
light_source {
  <0.44497405791520056, 0.8942483056949012, -0.04814618930173119> * LightRig_Distance
  color rgb <0.010772082464775552, 0.01757124894679085, 0.03119469721591754>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-040
light_source {
  <-0.47290730360575345, 0.31161653754334917, 0.8241685602629053> * LightRig_Distance
  color rgb <0.010021371993902926, 0.017797754126167124, 0.03041303397579787>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-041
light_source {
  <-0.7767333421516225, 0.29783255994827607, -0.5549604323054274> * LightRig_Distance
  color rgb <0.010130354951537253, 0.017508268476831984, 0.028998699812976127>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-042
light_source {
  <0.011588144883736091, 0.612999277440004, -0.7899984814897979> * LightRig_Distance
  color rgb <0.010994003953544095, 0.01694562793414328, 0.027414129930141244>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-043
light_source {
  <0.33928388449218866, 0.7732564951039849, -0.5356872581118506> * LightRig_Distance
  color rgb <0.011632253145065894, 0.016787894791056312, 0.025648474549369922>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-044
light_source {
  <-0.9486388662996397, 0.09311245210342042, 0.3023480984048393> * LightRig_Distance
  color rgb <0.015551066940400801, 0.015945895606917223, 0.016375736851446446>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-045
light_source {
  <-0.6931596885248744, -0.06141530827994594, 0.7181627991708971> * LightRig_Distance
  color rgb <0.019639090021055062, 0.015472424147049125, 0.006882803805006785>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-046
light_source {
  <-0.4357089012057015, 0.5996022300824638, -0.6712934671887223> * LightRig_Distance
  color rgb <0.008070247912671516, 0.01617988906185395, 0.03256183463176404>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-047
light_source {
  <0.4801392767969765, 0.6680230100429945, 0.5685169592281077> * LightRig_Distance
  color rgb <0.00796148672173362, 0.016081292677970895, 0.03314660013016958>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-048
light_source {
  <-0.8915406603533851, 0.4302755597608778, 0.1414856657372521> * LightRig_Distance
  color rgb <0.007686485299141429, 0.01614752003844214, 0.03197710182724579>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-049
light_source {
  <-0.1238800331280225, 0.5964439934106831, 0.7930373888515705> * LightRig_Distance
  color rgb <0.006764487011370402, 0.015950072709631714, 0.03578913753704933>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-050
light_source {
  <0.4302859527523644, -0.16124238705736477, -0.8881750342584692> * LightRig_Distance
  color rgb <0.020890347857650694, 0.01482349440375527, 0.005151826210339892>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-051
light_source {
  <-0.6841932845799489, 0.7064239100620845, -0.18123136767209216> * LightRig_Distance
  color rgb <0.0063727531371255836, 0.015479117989237635, 0.036023538878499135>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-052
light_source {
  <-0.5508304132341921, 0.726595129957833, 0.41066455042748556> * LightRig_Distance
  color rgb <0.006203865103519339, 0.015416788922309266, 0.03666838257358369>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-053
light_source {
  <-0.0786344607140836, 0.9409829403465694, -0.32919253874431914> * LightRig_Distance
  color rgb <0.008193275865599838, 0.015341825761265509, 0.031038653115829533>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-054
light_source {
  <-0.022217946116961342, 0.9500241920493403, 0.3113846454007359> * LightRig_Distance
  color rgb <0.006829993932838818, 0.014442306186495644, 0.03219718563729466>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-055
light_source {
  <-0.13083648943637766, -0.20020598124213304, -0.9709785672747053> * LightRig_Distance
  color rgb <0.01632573233512541, 0.012662409232652088, 0.004762925591241235>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-056
light_source {
  <-0.8040525763514743, -0.11704280136037867, -0.582924040602437> * LightRig_Distance
  color rgb <0.014986612911065626, 0.012563144013274912, 0.007042320323252992>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-057
light_source {
  <0.9147887728396519, -0.33101562017426, 0.23149548653737154> * LightRig_Distance
  color rgb <0.015290564818040154, 0.01189432350085877, 0.0028658185197017664>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-058
light_source {
  <0.324953737021265, -0.9340745251387526, 0.1480197631491438> * LightRig_Distance
  color rgb <0.013649485566114271, 0.012516251110598089, 0.0015092210500752888>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-059
light_source {
  <0.47984859686140924, -0.2879034447439718, 0.828768321423238> * LightRig_Distance
  color rgb <0.013434781083185666, 0.011098352010192656, 0.003713436953370208>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-060
light_source {
  <0.3924554507770508, -0.6375416322091286, -0.6629625829226728> * LightRig_Distance
  color rgb <0.013300586876650889, 0.010979758863589482, 0.0020341925331950187>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-061
light_source {
  <-0.2651471707795271, -0.5283655189738649, 0.8065524509832518> * LightRig_Distance
  color rgb <0.013295668718187376, 0.01085676826095148, 0.002731800314927732>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-062
light_source {
  <-0.8545842874348417, -0.482099808417, 0.19304266469818504> * LightRig_Distance
  color rgb <0.013820594687411184, 0.01062161661030198, 0.002861902717304523>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// light-063
light_source {
  <-0.3694695898526988, -0.7714646284926577, -0.5180101824855992> * LightRig_Distance
  color rgb <0.011098563543616359, 0.011370959723082146, 0.0018946274299431723>
  parallel
  point_at <0, 0, 0>
  transform { LightRig_Transform }
}
// The residual: 0 fill lights.

#version LightRig_Version;
#end
