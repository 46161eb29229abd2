<?xml version="1.0" encoding="utf-8"?>
<!-- Light rig written by lightrig 0.1.0 from samples/sunrise.exr (sha256 b97206217e29763d62d9a65ad2d7058460acfb4824659e7a59f5bde374f21937) -->
<scene version="3.0.0">
    <emitter type="directional" id="light-000">
        <vector name="direction" x="-0.8011514455974243" y="-0.13771259327452248" z="-0.5824015821327782"/>
        <rgb name="irradiance" value="1.2503432507796035, 1.2747562018148266, 0.8826961898338619"/>
    </emitter>
    <emitter type="directional" id="light-001">
        <vector name="direction" x="-0.8048762697996047" y="-0.13767523039543803" z="-0.5772518698532183"/>
        <rgb name="irradiance" value="1.2497490657768924, 1.1867890299906525, 1.1499329223538193"/>
    </emitter>
    <emitter type="directional" id="light-002">
        <vector name="direction" x="-0.8036884846979516" y="-0.143963896107864" z="-0.5773726839584244"/>
        <rgb name="irradiance" value="1.2037138610330973, 1.201876099464044, 0.9839755570829573"/>
    </emitter>
    <emitter type="directional" id="light-003">
        <vector name="direction" x="-0.8002639888714494" y="-0.143694803075522" z="-0.5821763922426292"/>
        <rgb name="irradiance" value="1.2119532088193454, 1.1708195278375784, 0.42117311512827305"/>
    </emitter>
    <emitter type="directional" id="light-004">
        <vector name="direction" x="-0.8019322495415622" y="-0.15909870550864552" z="-0.5758404892421883"/>
        <rgb name="irradiance" value="0.23882677876333366, 0.17603167635270192, 0.06085896336607712"/>
    </emitter>
    <emitter type="directional" id="light-005">
        <vector name="direction" x="-0.8084222079868109" y="-0.11511471960641027" z="-0.5772366368861795"/>
        <rgb name="irradiance" value="0.2139615692870663, 0.15958733052669571, 0.06798619058831912"/>
    </emitter>
    <emitter type="directional" id="light-006">
        <vector name="direction" x="-0.7913079713816343" y="-0.14676201739983583" z="-0.5935424202840202"/>
        <rgb name="irradiance" value="0.19209037999942474, 0.13758296330387734, 0.05530996389429119"/>
    </emitter>
    <emitter type="directional" id="light-007">
        <vector name="direction" x="-0.7938437198701189" y="-0.13572289886943978" z="-0.5927827959254959"/>
        <rgb name="irradiance" value="0.19261676009392315, 0.1369641238440393, 0.04656173666264689"/>
    </emitter>
    <emitter type="directional" id="light-008">
        <vector name="direction" x="-0.7095521600945154" y="-0.15292542872182843" z="-0.6878586667008362"/>
        <rgb name="irradiance" value="0.11235012902127592, 0.11381128745312748, 0.07682060979217226"/>
    </emitter>
    <emitter type="directional" id="light-009">
        <vector name="direction" x="-0.5972345737628256" y="-0.09558172311469279" z="-0.7963510520547847"/>
        <rgb name="irradiance" value="0.11238265700346334, 0.09980664159002485, 0.058935219658392095"/>
    </emitter>
    <emitter type="directional" id="light-010">
        <vector name="direction" x="-0.8435712593057444" y="0.007103487196918966" z="-0.5369702700736455"/>
        <rgb name="irradiance" value="0.13615032905525853, 0.09353710627620294, 0.03600648807215555"/>
    </emitter>
    <emitter type="directional" id="light-011">
        <vector name="direction" x="-0.7560546840946081" y="-0.010282267870253296" z="-0.6544276809747939"/>
        <rgb name="irradiance" value="0.1325645510304262, 0.09333592636774833, 0.037945718397997694"/>
    </emitter>
    <emitter type="directional" id="light-012">
        <vector name="direction" x="-0.8690339281239228" y="-0.12216364931333257" z="-0.47943307620141695"/>
        <rgb name="irradiance" value="0.10653153665029562, 0.09780239528661117, 0.05916970444326609"/>
    </emitter>
    <emitter type="directional" id="light-013">
        <vector name="direction" x="-0.8254642021547163" y="-0.28286578444417404" z="-0.4884626894163563"/>
        <rgb name="irradiance" value="0.08702327081422144, 0.09946398153079163, 0.08379647851139015"/>
    </emitter>
    <emitter type="directional" id="light-014">
        <vector name="direction" x="-0.5953816986260082" y="-0.28815950916959965" z="-0.7499898200751425"/>
        <rgb name="irradiance" value="0.08338478303846447, 0.09743754171870325, 0.08787543952751838"/>
    </emitter>
    <emitter type="directional" id="light-015">
        <vector name="direction" x="-0.7198591274031074" y="-0.31830575461128235" z="-0.6168340808319357"/>
        <rgb name="irradiance" value="0.08214792450564995, 0.09741796593138491, 0.08717999233912817"/>
    </emitter>
    <emitter type="directional" id="light-016">
        <vector name="direction" x="-0.9111397920368532" y="-0.20657102963712173" z="-0.35658475722007427"/>
        <rgb name="irradiance" value="0.0862891983637846, 0.09193998855667797, 0.07012756162039463"/>
    </emitter>
    <emitter type="directional" id="light-017">
        <vector name="direction" x="-0.44075989185176034" y="-0.20286944651097172" z="-0.8743996256901969"/>
        <rgb name="irradiance" value="0.08221094889941359, 0.08968495311559663, 0.07573421615385544"/>
    </emitter>
    <emitter type="directional" id="light-018">
        <vector name="direction" x="-0.7890946355796087" y="-0.4728327086766655" z="-0.3921210090073884"/>
        <rgb name="irradiance" value="0.07011665752076557, 0.08722632640737202, 0.09316602038867004"/>
    </emitter>
    <emitter type="directional" id="light-019">
        <vector name="direction" x="-0.9771252150780415" y="-0.21187265810477574" z="-0.0183382334565798"/>
        <rgb name="irradiance" value="0.07387800254982135, 0.08468833260914199, 0.07803466654547142"/>
    </emitter>
    <emitter type="directional" id="light-020">
        <vector name="direction" x="-0.6177398073018914" y="-0.5462528965706114" z="-0.5656901125729873"/>
        <rgb name="irradiance" value="0.06091389093094903, 0.07986427938516058, 0.0934246467873105"/>
    </emitter>
    <emitter type="directional" id="light-021">
        <vector name="direction" x="-0.9082178546658508" y="-0.3459765300078395" z="-0.23545821104793524"/>
        <rgb name="irradiance" value="0.06474190800386782, 0.07768671082557671, 0.07744569100909471"/>
    </emitter>
    <emitter type="directional" id="light-022">
        <vector name="direction" x="-0.4456807240278372" y="-0.4820041824717285" z="-0.7543478377444873"/>
        <rgb name="irradiance" value="0.0579514254460877, 0.07509212390638131, 0.08778598676417036"/>
    </emitter>
    <emitter type="directional" id="light-023">
        <vector name="direction" x="-0.21507920697107716" y="-0.16057875087239434" z="-0.963304416836627"/>
        <rgb name="irradiance" value="0.06589323586591807, 0.07147508371812748, 0.0622604985493504"/>
    </emitter>
    <emitter type="directional" id="light-024">
        <vector name="direction" x="-0.8846572487029185" y="-0.46538422784434136" z="-0.028267875603033538"/>
        <rgb name="irradiance" value="0.051909931928074, 0.07013869470849324, 0.08837357431903896"/>
    </emitter>
    <emitter type="directional" id="light-025">
        <vector name="direction" x="-0.23375574370602895" y="-0.4012185631573127" z="-0.8856533841534298"/>
        <rgb name="irradiance" value="0.050692189653014794, 0.06888961636643054, 0.08658238924735158"/>
    </emitter>
    <emitter type="directional" id="light-026">
        <vector name="direction" x="0.07384434509972007" y="-0.2711040634689371" z="-0.9597132902421557"/>
        <rgb name="irradiance" value="0.050452181623867, 0.06755207614198246, 0.08418177971580774"/>
    </emitter>
    <emitter type="directional" id="light-027">
        <vector name="direction" x="-0.9043555039013456" y="-0.26128231227490567" z="0.33745025686109914"/>
        <rgb name="irradiance" value="0.050877968370377565, 0.06735830049141595, 0.08199522268325364"/>
    </emitter>
    <emitter type="directional" id="light-028">
        <vector name="direction" x="-0.6781948360234161" y="-0.6968637155820034" z="-0.23330822166485343"/>
        <rgb name="irradiance" value="0.046978530306223384, 0.06470103338515128, 0.09021624233023341"/>
    </emitter>
    <emitter type="directional" id="light-029">
        <vector name="direction" x="-0.34134909407893005" y="-0.7712886043898052" z="-0.5372100936411381"/>
        <rgb name="irradiance" value="0.04363448981807928, 0.06300607611893909, 0.09596824446747837"/>
    </emitter>
    <emitter type="directional" id="light-030">
        <vector name="direction" x="0.7480995596399117" y="-0.3223964731471288" z="0.5800065197640997"/>
        <rgb name="irradiance" value="0.03456343507599653, 0.0629547899663323, 0.10922705489796863"/>
    </emitter>
    <emitter type="directional" id="light-031">
        <vector name="direction" x="0.9681950150971446" y="-0.1616933141294228" z="-0.19092848113071972"/>
        <rgb name="irradiance" value="0.046672105500791546, 0.06016967703817991, 0.07940698670106151"/>
    </emitter>
    <emitter type="directional" id="light-032">
        <vector name="direction" x="-0.7199846195191834" y="-0.269748376576443" z="0.6394200192285117"/>
        <rgb name="irradiance" value="0.04305442231962723, 0.059862966657721825, 0.08359410982700519"/>
    </emitter>
    <emitter type="directional" id="light-033">
        <vector name="direction" x="-0.6991128866392301" y="0.2227250560275829" z="-0.6794370619509014"/>
        <rgb name="irradiance" value="0.07799158528063692, 0.0530481509332744, 0.014716877672220434"/>
    </emitter>
    <emitter type="directional" id="light-034">
        <vector name="direction" x="-0.4143147294423865" y="0.09581403240077688" z="-0.9050762267136314"/>
        <rgb name="irradiance" value="0.07340771986031613, 0.05316219051260313, 0.022324948615704894"/>
    </emitter>
    <emitter type="directional" id="light-035">
        <vector name="direction" x="-0.7576162106735569" y="-0.6127171655886363" z="0.22493410661273316"/>
        <rgb name="irradiance" value="0.03666976824738326, 0.0564189916579973, 0.0907474166827612"/>
    </emitter>
    <emitter type="directional" id="light-036">
        <vector name="direction" x="-0.27602792125102116" y="-0.3263297823088355" z="0.9040561154420163"/>
        <rgb name="irradiance" value="0.03353745061500256, 0.056204731299532046, 0.0950121945850915"/>
    </emitter>
    <emitter type="directional" id="light-037">
        <vector name="direction" x="0.759651135057718" y="-0.2577382004331196" z="-0.5970771918630101"/>
        <rgb name="irradiance" value="0.03526722620610083, 0.05622111998844996, 0.08676741883130436"/>
    </emitter>
    <emitter type="directional" id="light-038">
        <vector name="direction" x="0.4415696233689823" y="-0.2801003371880009" z="0.8523849299611902"/>
        <rgb name="irradiance" value="0.033699577974098435, 0.05618306432029854, 0.09120980446452756"/>
    </emitter>
    <emitter type="directional" id="light-039">
        <vector name="direction" x="0.9493270263048589" y="-0.08780347944429381" z="0.30177598666005495"/>
        <rgb name="irradiance" value="0.052911691898694956, 0.05406263594356476, 0.05481167054512532"/>
    </emitter>
    <emitter type="directional" id="light-040">
        <vector name="direction" x="0.408916109708828" y="-0.17958876065186957" z="-0.8947264902014038"/>
        <rgb name="irradiance" value="0.04340387530016726, 0.05512733751858601, 0.06743312532548754"/>
    </emitter>
    <emitter type="directional" id="light-041">
        <vector name="direction" x="0.0978762650944482" y="-0.11331763671064941" z="0.9887261248401777"/>
        <rgb name="irradiance" value="0.046683113612470704, 0.05404899885689207, 0.061946654178275266"/>
    </emitter>
    <emitter type="directional" id="light-042">
        <vector name="direction" x="0.011670469707211808" y="-0.6491057740332506" z="-0.7606086340908231"/>
        <rgb name="irradiance" value="0.03413950685015783, 0.05400531951371544, 0.09057915885647752"/>
    </emitter>
    <emitter type="directional" id="light-043">
        <vector name="direction" x="-0.4062962371181771" y="-0.9132407248500579" z="-0.030244771100982688"/>
        <rgb name="irradiance" value="0.031167848706989566, 0.05222784990371171, 0.09507555059241832"/>
    </emitter>
    <emitter type="directional" id="light-044">
        <vector name="direction" x="0.8993815718765876" y="-0.41354271852876245" z="0.14175756812473558"/>
        <rgb name="irradiance" value="0.02565041200082385, 0.05301565728316299, 0.10332266038473178"/>
    </emitter>
    <emitter type="directional" id="light-045">
        <vector name="direction" x="0.14238374387377511" y="-0.5857003592496807" z="0.7979235293280191"/>
        <rgb name="irradiance" value="0.021723731355699435, 0.05109773335145615, 0.11406197952827722"/>
    </emitter>
    <emitter type="directional" id="light-046">
        <vector name="direction" x="0.5567476326653349" y="-0.7362313809146602" z="0.38470173807514557"/>
        <rgb name="irradiance" value="0.02031608601277481, 0.050597762700584414, 0.1206700336121853"/>
    </emitter>
    <emitter type="directional" id="light-047">
        <vector name="direction" x="-0.4854822403194897" y="-0.6436741968893245" z="0.5915999683851009"/>
        <rgb name="irradiance" value="0.025253001294700626, 0.05080676855425044, 0.10395381308866397"/>
    </emitter>
    <emitter type="directional" id="light-048">
        <vector name="direction" x="0.7193157890821463" y="-0.6607064365626425" z="-0.21459683190071613"/>
        <rgb name="irradiance" value="0.021003571862184905, 0.05058868763719444, 0.11573122902688401"/>
    </emitter>
    <emitter type="directional" id="light-049">
        <vector name="direction" x="0.6931752794255016" y="0.08414445430778973" z="0.7158405847691383"/>
        <rgb name="irradiance" value="0.06136044560363262, 0.04749563670309764, 0.01892738481093383"/>
    </emitter>
    <emitter type="directional" id="light-050">
        <vector name="direction" x="-0.9583766081318067" y="0.10008815807517252" z="-0.26738855173490983"/>
        <rgb name="irradiance" value="0.06689901161190374, 0.04579473335008254, 0.016719464888825416"/>
    </emitter>
    <emitter type="directional" id="light-051">
        <vector name="direction" x="0.4436281263002107" y="-0.5873030840407576" z="-0.6769558132046577"/>
        <rgb name="irradiance" value="0.024321107063410504, 0.048672107366351414, 0.0975661007678175"/>
    </emitter>
    <emitter type="directional" id="light-052">
        <vector name="direction" x="0.13232799597418446" y="-0.9544576171158393" z="-0.2673947617493841"/>
        <rgb name="irradiance" value="0.02377092733139887, 0.04583283548231327, 0.09521108245172823"/>
    </emitter>
    <emitter type="directional" id="light-053">
        <vector name="direction" x="0.015661097461575138" y="-0.9301593105313293" z="0.36682201005144344"/>
        <rgb name="irradiance" value="0.02035914375065761, 0.04390222155601214, 0.09923066103624562"/>
    </emitter>
    <emitter type="directional" id="light-054">
        <vector name="direction" x="0.08495090706049738" y="0.19122645466093896" z="-0.9778628668823695"/>
        <rgb name="irradiance" value="0.05237659099435728, 0.04075837171756542, 0.015839736620159882"/>
    </emitter>
    <emitter type="directional" id="light-055">
        <vector name="direction" x="-0.8907619196193856" y="0.3225228923549956" z="0.320190859430677"/>
        <rgb name="irradiance" value="0.0459335105870165, 0.03633045235469472, 0.009818602040837744"/>
    </emitter>
    <emitter type="directional" id="light-056">
        <vector name="direction" x="0.7811510254253712" y="0.19589385627482875" z="-0.5928141973254926"/>
        <rgb name="irradiance" value="0.04313259550057071, 0.03511256472887132, 0.014963052889435316"/>
    </emitter>
    <emitter type="directional" id="light-057">
        <vector name="direction" x="-0.8278551636641861" y="0.4905097411744609" z="-0.27213236082374875"/>
        <rgb name="irradiance" value="0.04374687933473124, 0.03389751130813372, 0.0068444940174240245"/>
    </emitter>
    <emitter type="directional" id="light-058">
        <vector name="direction" x="-0.4408115464555657" y="0.31170781876667514" z="0.8417383300237516"/>
        <rgb name="irradiance" value="0.03996001573984157, 0.032834550374278015, 0.01007865319048601"/>
    </emitter>
    <emitter type="directional" id="light-059">
        <vector name="direction" x="-0.2848407258613789" y="0.9451068052533286" z="0.16012147749321323"/>
        <rgb name="irradiance" value="0.036186806294314915, 0.03369359959159408, 0.004025958171257452"/>
    </emitter>
    <emitter type="directional" id="light-060">
        <vector name="direction" x="0.8347771017790925" y="0.5207525644153883" z="0.17878466656874042"/>
        <rgb name="irradiance" value="0.04048693257316192, 0.031576703551634, 0.008495955138879201"/>
    </emitter>
    <emitter type="directional" id="light-061">
        <vector name="direction" x="-0.29859352763520564" y="0.7005663692939698" z="-0.6481116165203558"/>
        <rgb name="irradiance" value="0.037234134170705424, 0.031910988452279146, 0.005514980183995288"/>
    </emitter>
    <emitter type="directional" id="light-062">
        <vector name="direction" x="0.2779177760864101" y="0.5526886452417648" z="0.7856824874947937"/>
        <rgb name="irradiance" value="0.03648876601613877, 0.029676455372461972, 0.0077471769026355285"/>
    </emitter>
    <emitter type="directional" id="light-063">
        <vector name="direction" x="0.36629765778455614" y="0.7794855065288734" z="-0.5081617567398928"/>
        <rgb name="irradiance" value="0.028686245738508902, 0.02964487583183055, 0.005009799621421858"/>
    </emitter>
</scene>
