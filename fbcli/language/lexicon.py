"""Near-synonyms of the grammar's words, both languages, for the nearest-sentence fallback.

`SYNONYMS` maps a word the grammar does not know (lower case, accents as typed and without) to
the in-grammar words it may stand for; substituting one costs `SYNONYM_COST`. `FILLERS` are words
people put into an utterance that carry no meaning for the robot: deleting one is cheap;
`MEANING_WORDS` turn a meaning around: deleting one is never allowed.
"""
from __future__ import annotations

import re
import unicodedata

# The one table of chat spellings ("u", "pls", «xfa», «q»): the grammar's (morph.py), which the readings
# apply; the fallback reads it too (its single-word entries as near-synonyms, and in `RESPELLINGS`).
from fbcli.language.morph import CHAT_EN, CHAT_ES
from fbcli.language.tokens import fold
from fbcli.language.vocab import lang_of

SYNONYM_COST = 0.35

# The one word pattern of the fallback's rules (fallback.py, slots.py, strays.py, clauses.py): a number
# with its decimals ("1.5", "2,5"), a percent sign, a word with apostrophes inside ("that's", «pa'l»).
# The text is the normaliser's (one apostrophe, normalise.apostrophes) before any rule reads it.
WORD = re.compile(r"\d+(?:[.,]\d+)?|%|[^\W\d_]+(?:'[^\W\d_]+)*")

_PAIRS = """
# English: amounts and hedges
teeny tiny | weeny tiny | itsy tiny | titchy tiny | bitty bit | jot bit | whisker hair | skosh bit
smidgin smidgen | scooch scoot | shimmy scoot | tiniest tiny | slight slightly | little little | lil little
lots lots | loads loads | bunch lot | ton ton | heaps heaps | mile miles | ways way
significant much | plenty much | considerable much | massively much | substantially much
dramatically much | greatly much | enormously hugely | modestly slightly | subtly slightly | mildly slightly
# English: directions and manners
leftward left | rightward right | leftish left | rightish right | upwardly up | skyward up | downward down
nearer nearer | closer closer | forward farther | ahead farther | upward upwards
speedier faster | rapidly quickly | swiftly quickly | quick quick | snappier faster | slowlier slower
leisurely slowly | gradually slowly | delicately gently | tenderly gently | carefully carefully
cautiously carefully | forcefully harder | forcibly harder | harshly hard | firm firmer | tight tight
looser gentler | loose gentler | weaker softer | lighter lighter
# English: verbs
budge move | transfer move | position put | drag pull | wiggle nudge | jiggle nudge | tweak nudge | adjust move | reposition move | relocate move
shunt shove | carry bring | haul pull | tug pull | yank pull | hoist lift | elevate raise | raise raise
seize grab | grasp grab | clamp grip | clench squeeze | accelerate faster | decelerate slower
rush hurry | hustle hurry | snatch grab | collect pick | retrieve get | deposit put | stash put | park put | lay put
return return | deliver bring | give give | tap press | punch press | poke push
# English: things and places
tray box | crate box | container box | basket box | bucket bin | bench table | desk table
workbench table | counter table | rack shelf | ledge shelf | shelving shelf | shelve shelf
driver screwdriver | mallet hammer | pincers pliers | tongs pliers | shelves shelf | plier pliers | brick block | cuboid cube
knob button | switch button | centre centre | midpoint middle
# English: approvals, stops, undo
alright fine | gorgeous great | splendid great | neat great | sorted fine | precisely exactly
absolutely yes | indeed yes | affirmative yes | okie okay | allright fine | okey okay | fab great | ace great | grand fine | cheers thanks
ta thanks | superb excellent | fantastic great | wonderful great | terrific great | marvellous great
whoa stop | woah stop | reverse undo | rewind undo | pause stop | cease stop | revert undo | oops undo
# English: more spoken forms
teensy tiny | thankyou thanks
descend lower | sink lower | hasten hurry | nearby near | lefthand left | righthand right
rather much | heaps heaps | oodles loads | shedloads loads | buttload loads
# Spanish: amounts and hedges
poquillo poquito | poquitín poquitín | pelillo pelín | chispa pizca | chispita pizca | pizquita pizca
tantico tantito | pelito pelito | montonazo montón | cacho poco | pizco pizca
# Spanish: directions and manners
veloz rápido | apúrate acelera | apurate acelera | apura acelera | afloja suave | velozmente rápidamente | lentito despacito | pausado despacio | pausadamente despacio
suavito suave | delicado suave | fuertecito fuerte | duro fuerte | arribita arriba | abajito abajo
izquierdo izquierda | derecho derecha | adelante fondo | delante fondo
# Spanish: verbs
menea mueve | acomoda coloca | ubica coloca | sitúa coloca | situa coloca | acomódalo colócalo
acomodalo colócalo | ubícalo colócalo | ubicalo colócalo | sitúalo colócalo | alza sube | eleva sube
álzalo súbelo | alzalo súbelo | elévalo súbelo | elevalo súbelo | desciende baja | desliza mueve | arrastra mueve | empuja mueve | muévelo muévelo | corre corre
deposita pon | posa pon | suelta deja | pilla coge | atrapa coge | sujeta coge | entrégame dame
entregame dame | pasa pásame | acerca acércame | trae tráeme | aprieta aprieta | presiona presiona
# Spanish: diminutives and voseo
cerquita cerca | lejitos lejos | despacico despacito | rapidito rápido | rapidillo rápido
fuertito fuerte | bastantito bastante | poquitico poquito | poquillo poquito | porfi porfa | porfis porfa
mové mueve | poné pon | dejá deja | agarrá agarra | bajá baja | subí sube | ponelo ponlo | movelo muévelo
subilo súbelo | bajalo bájalo | acercalo acércalo | alejalo aléjalo | pasámelo pásamelo | dámelo dámelo
# Spanish: things and places
cajita caja | recipiente caja | contenedor caja | cesta caja | repisa estante | anaquel estante
mesita mesa | banco mesa | mazo martillo | pinzas alicates | desarmador destornillador
martillito martillo | cubito cubo | tenacillas tenazas
desatornillador destornillador | dado cubo | pulsador botón | botoncito botón
# Spanish: approvals, stops, undo
okey vale | chido genial | bacán genial | bacan genial | increíble genial | maravilloso genial | buenísimo genial | chévere genial | guay genial | bárbaro genial | fenomenal genial
basta para | revierte deshaz | anula deshaz
# Spanish: voseo and usted imperatives of the grammar's verbs, regional intensifiers
pará para | pare para | hacelo hazlo | hágalo hazlo | salí sal | salga sal | harto mucho
# Session 6: near-synonyms from general knowledge (not from the tables' rows), both languages
# English: verbs of moving and putting, of speed and force
jog move | swing move | steer move | guide move | transport move | shuffle scoot | sidle scoot
heave lift | hike raise | plonk put | plop put | bung put | slot put | tuck put | settle put
clutch grip | squish squash | quicken faster | slacken loosen | soften gentler
# English: directions, amounts, speed and force words
lefter left | righter right | upper higher | taller higher | deeper lower | nearby near
fractionally slightly | minutely slightly | hardly barely | moderately somewhat | minuscule tiny
mini tiny | whit bit | iota bit | speck bit | sliver hair | alot lot | abit bit | alil little | lill little
rapid quick | brisk quick | briskly quickly | hastily quickly | hurriedly quickly | zippy quick
zippier faster | nippier faster | peppier faster | brisker faster | sluggish slow | sluggishly slowly
lazily slowly | unhurried slow | forceful hard | powerful strong | powerfully strongly
vigorously strongly | delicate gentle | softer softer | mils mm | mil mm
# English: hedges writers read at different levels (the grammar may ask rather than act on them)
tad bit | touch bit | wee little | tiniest tiny
# English: typed shorthand (the chat spellings are morph.py's one table, CHAT_EN / CHAT_ES: below)
tysm thanks
# Spanish: verbs of moving and putting, of force
desplaza mueve | traslada mueve | trasládalo muévelo | trasladalo muévelo | jala mueve | jálalo muévelo
jalalo muévelo | echa pon | estruja aprieta | recoloca coloca | recolócalo colócalo | menéalo muévelo
# Spanish: amounts, directions, speed and force words, regional forms
poquititito poquitito | chiquitito chiquito | gota pizca | gotita pizca | migaja pizca | trocito trozo
re muy | requete muy | recio fuerte | calmado tranquilo | lentísimo lento | rapidísimo rápido
parriba arriba | pabajo abajo | toque poco | cachito poquito | cachitito poquito | pelito pelito
# English and Spanish approvals and stops, regional and colloquial (session 6, general knowledge)
stellar great | brill brilliant | cracking great | peachy fine | champion great | beaut great
beauty great | ripper great | righto okay | rightio okay | righty okay | dokey okay | okie okay
impeccable perfect | flawless perfect | spotless perfect | ideal perfect
joya genial | padre genial | impecable perfecto | espectacular genial | lujo genial | chulo genial
buenisimo genial | perfectisimo perfecto | aguanta espera | espérate espera | esperate espera
# Spanish regional amounts, speed words and directions
mogollón montón | mogollon montón | bocha montón | burrada montón | barbaridad montón | volando rápido
despacín despacio | despacín despacio | p'arriba arriba | pa'rriba arriba | p'abajo abajo | pa'bajo abajo
palante adelante | pa'lante adelante
tris pizca | miaja pizca | miajita pizca | nadita pizca | tranqui tranquilo | cuidadito cuidado
tick notch | squidge smidge | titch tiny | bitsy bit
# Session 7: words of many varieties and registers for the grammar's verbs, amounts, speeds,
# forces, objects and places (general knowledge of both languages, not the writers' rows)
# English: verbs of pressing, moving, putting, taking (gamer, technical, regional)
mash press | jab press | click press | actuate press | trigger press | depress press | thumb press
strafe move | displace move | translate move | lerp move | offset move | mosey move | creep nudge
scootch scoot | skootch scoot | skooch scoot | schooch scoot | budge move | wiggle nudge | step move
spawn put | stow put | plant put | dump put | rest put | perch put | pop put | bung put
loot grab | nab grab | snag grab | fetch fetch | cop grab | procure get | obtain get | acquire get
mount raise | climb raise | ascend raise | hoist lift | levitate lift | drop drop | dip lower | sink lower
# English: amounts and degrees (regional and informal)
hella way | wicked way | mega way | uber way | bare lots | mad way | crazy way | deadly great | savage great | class great | belter great | braw great
lush great | mint great | sound fine | sorted fine | boss great | dope great | sick great | lit great
fire great | goated great | bussin great | noice nice | nice nice | gucci fine | chill fine | aight fine
ight fine | iight fine | ayt fine | kewl fine | coolio fine | swell great | dandy fine | peachy fine
heap lot | heaps heaps | stacks loads | tonnes tons | tons tons | shedload loads | truckload loads | boatload loads
skosh bit | smidgeon smidgen | tiddle tiny | teensiest tiny | weeniest tiny | tiniest tiny | eensy tiny
fraction fraction | fractionally slightly | marginally slightly | barely slightly | nudge nudge
# English: speeds and forces
pronto quickly | snappy quick | speedy quick | lively quick | sharpish quickly | zoom faster | zoomier faster
gentle gentle | gentlier gentler | soft soft | tender gentle | dainty gentle | feather gentle | lightly gently
firmly harder | tightly tighter | snug tight | snugger tighter | tighten tighten | loosen loosen | slacker looser
crawl slowly | slowish slow | poky slow | pokey slow | snail slowly
# English: approvals and stops
yass yes | yas yes | yess yes | yesh yes | yeppers yes | bet okay | word okay | facts okay
affirm yes | acknowledged okay | confirmed okay
done done | finito done | nailed perfect | bingo perfect | bullseye perfect | hold stop | freeze freeze
# Spanish: verbs of pressing, taking, moving, going back (regional)
apachá pulsa | apacha pulsa | apachale pulsa | apáchale pulsa | aplasta pulsa | aplaste pulsa | aplastá pulsa
toca pulsa | tocá pulsa | pincha pulsa | pinchá pulsa | oprima pulsa | presione pulsa | dele dale | pique pulsa
trinca coge | trincá coge | chapa coge | chapá coge | cacha coge | agarre coge | agárralo cógelo | tome toma
regresa vuelve | regresá vuelve | regrésate vuelve | regresate vuelve | retorna vuelve | devuélvete vuelve
levántalo súbelo | levantalo súbelo | alzá sube | subí sube | bajá baja | mové mueve | corré corre
# Spanish: amounts and degrees (regional)
mazo mucho | chin poquito | chinchín poquito | chinito poquito | mijita pizca | mijilla pizca | miajita pizca
jartá montón | jartón montón | jarta montón | pocotón montón | pocote montón | toco montón | banda montón
chorro montón | chingo montón | vergo montón | vergal montón | putamadral montón | montonal montón
cantidad montón | burrada montón | pilón montón | full muy | super muy | súper muy | recontra muy
archi muy | bien muy | pelín pelín | pelillo pelín | pelito pelito | chispito pizca | chispazo pizca
tiquito poquito | tiquitico poquito | pichín poquito | poquitín poquitín | poquet poquito | poquico poquito
# Spanish: speeds, forces, approvals (regional)
ligero rápido | ligerito rápido | apurado rápido | volado rápido | embalado rápido
suavecito suave | suavemente suavemente | lentamente lentamente | pasito despacio | despacito despacito
clavado perfecto | niquelado perfecto | bacano genial | chimba genial | tuanis genial
macanudo genial | piola genial | bárbaro genial | brutal genial | mortal genial | chachi genial
guay genial | fetén genial | pistonudo genial | regio genial | bakán genial | bacanísimo genial
listongo listo | estuvo está
aparta aléjalo | apártalo aléjalo | apartalo aléjalo | retíralo aléjalo | retiralo aléjalo | fino genial
filete genial | cojonudo genial | mola genial | wepa genial | substantially much | massively much
pan move | tilt move | swing move | chilero genial | chivo genial | bacano genial
proceed go | distally farther | proximally closer | rather slightly | scrap reset | wipe reset
# Spanish: typed shorthand (and morph.py's CHAT_ES)
porfavor porfa | grax gracias | oka vale | okis vale | sip sí
# Session 8: Tagalog "medyo" (somewhat) in Philippine English
medyo slightly
# Spanish: superlatives of the amount words, regional names for a shelf (Puerto Rico)
hartísimo muchísimo | hartisimo muchísimo | bastantísimo muchísimo | tablillero estante | tablilla estante
"""

# Words that turn a meaning around ("not so fast", "aprieta menos", "too far left"): the search
# never drops one (it would propose the opposite), it may only match or substitute it. "the other
# way" / «al revés» is not "the way" (more of the same): "other", "otra", "revés" are never dropped;
# nor "back" / "overshot" ("overshot, go back a little" is not "go a little"), "ease" ("ease up on
# the grip" is not "up the grip") or the subject of a complaint ("está un poco bajo" is not "un poco
# más bajo": it's low, so higher), nor a stop ("stop, that's fine" is not an approval alone), an
# object pronoun ("hit me" is not "hit"), a place word ("next to the box" is not "to the box") or
# what a correction is about ("velocity up" is not "up", "a few cm" not "a cm"), or where ("ponlo
# ahí" is not "ponlo").
MEANING_WORDS = frozenset("""
not no don't dont never less too nor without half other opposite reverse back past overshot ease
it's its stop wait halt me us next near behind under beside below above outside underneath
few speed velocity force pressure grip here there
menos demasiado nunca tan ni sin medio media otra otro contrario revés reves está esta espera detente
quieto debajo detrás junto fuera lado velocidad fuerza presión presion
ahí ahi aquí aqui allí alli
atrás atras backwards backward
""".split())

# The one negation table (session 9): the words that negate what follows them, both languages
# ("not so fast", "don't put …", «nunca», «ni», «tampoco»), read by the parser (a negated clause is no
# explanation), agreement.py (a clause that turns its request round), slots.py (a denied direction,
# "more to the right, not left") and the parser's respelt negations; and the negations of varieties and
# learners before "so" / "too" ("nuh so fast", "nae so hard", "no so fast"), read as "not" (variants.py).
NEGATIONS = frozenset("not don't dont no never nunca ni tampoco".split())
# … those that forbid the request before its verb ("don't put …", "never do that", «nunca lo pongas»):
# what a variety's respelling of a word fbcli does not know may stand for ("doan", "dinnae", "neva")
PROHIBITIONS = frozenset({"don't", "never", "nunca"})


def negates(word: str) -> bool:
    """Whether `word` (folded) is a negation: one of NEGATIONS or an English "…n't" ("isn't", "won't")."""
    return word in NEGATIONS or word.endswith("n't")

VARIETY_NOT = frozenset("nuh nae nah naw no".split())
# … words that turn a request round without a negation ("go easy on it", «con calma», «tranquilo»)
EASING = frozenset("easy ease calma tranquilo".split())

# … and vocatives, interjections and expletives (a general class: "faster bro", «más rápido, pana»).
FILLERS = frozenset("""
um umm uh uhh er erm hmm mm oh ah like just really actually kindly maybe perhaps basically so well
hey robot also sort kind pretty totally definitely simply gonna immediately asap solo sólo rlly rly realy
honestly literally seriously
eh pues mira oye venga entonces porfa tío tía hombre vamos anda vaya che güey wey oiga dude buddy pal
red blue green yellow black white grey gray orange purple pink big small metal wooden
bro man boss chief fam homie guys champ mister righto alrighty welp yikes oof gosh geez jeez golly
huh uhm ahh oi blimey crikey damn dammit darn heck bloody freaking frickin flipping
pana parcero compa manito weon huevón boludo chamo chama cuate mijo mija amigo amiga jefe jefa macho
chaval guapo cariño hermano hermanito nomás nomas hala joder coño uf uy ay ey epa bah jo ostras caray
caramba híjole hijole chuta pucha
lol lmao lmfao rofl haha hahaha lel xd ngl tbh smh omg bruh bruv blud bredda bredren bredrin breda
brah bra dawg cuh cuz cuzzo fam lad lads laddie lass mucker cobber chum yaar bhai bhaiya arre arey accha
acha haan ji lah leh lor meh hor sia abeg oya sef jare abi shey ehen haba wahala innit init ennit sheesh
dang shoot shucks gee jeepers strewth flippin flipping effing frigging fricking friggin frickin yonder
copy roger wilco ack dem lang naman talaga nga eish chur howay acho aupa diay xopá cachai acere hágale hagale across gg irie voilà voila ehen wahala dey deh soh super proper dead real awful awfully mighty pure fierce totes hecka plumb
miarma illo quillo pisha tronco tronca colega mae maje pibe carnal mano compadre compay asere socio
broder bróder causa cumpa ñaño ñaña mijito papi mami po pue pué oe órale orale púchica puchica púchala
diantre caracho carajo dizque porfis ché chamo hostia hostias ostia carallo neno rapaz meu
rojo roja azul verde amarillo amarilla negro negra blanco blanca gris naranja grande pequeño pequeña
muna yan ayan ayun sige diba ba kasi yata ar wor already ag howzit nè tidy nobbut usted ustedes
yay yey woohoo yippee hooray yalla ugh urgh argh chango
""".split())


def _pairs(text: str) -> dict[str, tuple[str, ...]]:
    out: dict[str, list[str]] = {}
    for line in text.splitlines():
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        for pair in line.split("|"):
            word, target = pair.split()
            out.setdefault(word, []).append(target)
    return {w: tuple(t) for w, t in out.items()}


SYNONYMS: dict[str, tuple[str, ...]] = _pairs(_PAIRS)

# The grammar's verbs (imperatives, with their Spanish clitic forms) and the lexicon's verbs: the
# word right after a verb fills its slot ("press play": an object), and a word right before one is
# outside the request ("bro, put it …"; strays.py). Compared without accents.
_VERB_WORDS = """
move put go bring push pull shift slide nudge scoot shove drop draw lift raise lower pick grab take
get give hand pass fetch place set store stick pop chuck press hit tap punch squeeze grip hold keep
stay stop wait make do try come return leave show repeat undo use switch help quit exit reset list
change call say start tighten loosen crush squash bump boost ease relax hurry cut halt freeze cancel
abort increase decrease let let's speed slow edge
mueve muevelo muevete mueva mové movelo pon ponlo ponla ponle ponme poner coloca colocalo colocala
deja dejalo dejala dejame lleva llevalo llevate trae traelo traeme traemelo coge cogelo cogela cogeme
agarra agarralo agarrala agarrá dame damelo damela pasa pasame pasamelo pasamela sube subelo subela
subele baja bajalo bajala bajale acerca acercalo acercala acercame acercamelo aleja alejalo corre
correlo recorrelo arrima arrimalo aprieta aprietalo aprietale afloja aflojale presiona pulsa oprime
para parale parate espera vuelve repite repitelo deshaz deshazlo usa cambia ayuda ayudame sal
muestra muestrame ensena ensename guarda guardalo guardala mete metelo metela levanta levantalo
levantala recoge recogelo sujeta sujetalo toma tomalo tomala regalame alcanzame alcanzamelo devuelve
devuelvelo desplaza desplazalo empuja empujalo echalo frena acelera reduce aumenta incrementa
disminuye sigue haz hazlo empieza reinicia resetea olvida borra anula cancela apurate apurale
picale dale quedate
"""


def _plain(word: str) -> str:
    """`word` without its accents (the verbs are listed without them)."""
    return "".join(c for c in unicodedata.normalize("NFD", word) if not unicodedata.combining(c))


VERBS = frozenset(_VERB_WORDS.split())


def is_verb(word: str) -> bool:
    """Whether `word` (lower case) is a verb of the grammar or stands for one in `SYNONYMS`."""
    return _plain(word) in VERBS or any(_plain(t) in VERBS for t in SYNONYMS.get(word, ()))


# ---------------------------------------------------------------------------------------------
# Respellings: how people of many varieties spell or say the grammar's words (session 7).
#
# Not near-synonyms (another word for the same thing, `SYNONYMS`) but the same word as a variety
# pronounces or writes it: eye dialect and creoles (Caribbean, West African, Scots, Southern US,
# African American, Cockney: "di" the, "dat" that, "wid" with, "mek" make, "lef" left, "dung"
# down, "likkle" little, "mair" more), dictation homophones ("write" right, "hire" higher, "two"
# too), and Spanish as it is spoken from Andalusia and the Canaries to the Caribbean and the Andes
# («má'» más, «pa'» para, «pasao» pasado, «'tá» está, «mu'» muy, «na'» nada), with its
# regional diminutives (-iño, -ico, -illo, -ito on any word). The fallback reads an utterance
# respelled before anything else and asks about what that reads (fallback.py); it never acts on it.
# One table per language: a respelling applies only in an utterance of its language, and only to
# a word that is not a word of the grammar in that language (so Spanish «de», «mi», «di» stay).
_RESPELL = {
    "en": """
di the | de the | da the | duh the | teh the | tha the | thuh the | dah the
dat that | dhat that | dis this | dere there | deh there | den then
wid with | wit with | wiv with | wi with | widda with | tink think | ting thing
mi me | yuh you | ye you | youse you | yous you | y'all you | yall you | ya'll you | unu you
yer your | yuh's your | fi to | tae to | tuh to | inna in | pon on | upon on | an and | nd and
'n' and | 'n and | tek take | mek make | gi give | gie give | giz give | gies give
lef left | lft left | lerft left | rigt right | rigth right
ryt right | rait right | dung down | doon down | dwn down | doun down | op up | upp up | likkle little
lickle little | likle little | lil' little | li'l little | ickle little | tiddly tiny | liddle little
nuff lots | gwaan go | gwan go | farda further | fudda further | furda further | fada further
fuhther further | furthur further | furder further | farder farther | father farther | farer farther
mair more | mo more | moar more | mor more | moore more | mower more | moor more | mo' more
les less | lessa less | tree three | soff soft | sof soft | hart hard | haad hard
fas fast | fass fast | fastah faster | fasta faster | fastuh faster | slowah slower | slowa slower
highah higher | hiyer higher | hier higher | lowah lower | lowa lower
closah closer | closa closer | hardah harder | harda harder | softah softer | tightah tighter
furthah further | bettah better | lo low | loe low | whey way | aweigh away | awae away
two too | tu to | knot not | nott not | naw no | nae no | nah no
dinnae don't | dinna don't | doan don't | dun don't | neva never | nevah never | don' don't | aye yes | yep yes | yup yes | yeh yeah
gud good | gd good | gewd good | gr8 great | grt great | noice nice | nais nice | perf perfect | fyn fine
stap stop | stahp stop | sthap stop | gud good | kool cool | kewl cool | tanks thanks | tenk thanks | tenks thanks
bak back | bac back | frunt front | nex next | jus just | juss just | hol hold | han hand
aroun around | ova over | ovah over | ta to | gonnae going | finna going
fitna going | gon going | gunna going | boutta about | shud should | wud would | cud could
ye've you've | ye're you're | dan than | thoda little | thora little | bahut much
jaldi quickly | pleaze please | plez please | pliz please | plis please | pleas please
izquierda left | derecha right | arriba up | abajo down | despacio slowly | rápido quickly | rapido quickly
starboard right | mv move | rt right | lekker great | canny really
'ave have | 'av have | tha you | tha's you've | thi your | reyt right
""",

"es": """
má más | ma más | mah más | máh más | pa' para | p'a para | p'al para_el
pa'la para_la | na' nada | to' todo | mu' muy | ve vez | ve' vez | e es | e' es
'tá está | ta' está | 'ta está | ahi ahí | ai ahí
aki aquí | aqi aquí | aca acá | alla allá | aya allá | ayá allá | asi así | ací así | aorita ahorita
poquiño poco | poquitiño poquito | pouco poco | pouquinho poquito | mais más | muito mucho | muita mucha
devagar despacio | devagarinho despacito | rapidinho rápido | esquerda izquierda | direita derecha
pra para | pro para_el | lao lado | lau lado | pasao pasado | pasau pasado
quedao quedado | clavao clavado | clavaíto clavado | niquelao niquelado
cuidaíto cuidadito | cuidao cuidado | despaciyo despacito | mitá mitad
pol por | favol favor | mejol mejor | izquielda izquierda | poqui poquito
patrá para_atrás | pa'trá para_atrás | pa'tras para_atrás | pa'trás para_atrás | patrás para_atrás
patras para_atrás | palante para_adelante | pa'lante para_adelante | pa'delante para_adelante
parriba para_arriba | pa'rriba para_arriba | pa'arriba para_arriba | pabajo para_abajo | pa'bajo para_abajo
pa'abajo para_abajo | paca para_acá | pa'cá para_acá | pa'ca para_acá | pacá para_acá | palla para_allá
pa'llá para_allá | pa'lla para_allá | pallá para_allá | pa'allá para_allá
left izquierda | right derecha | up arriba | down abajo | slow despacio | fast rápido | slower despacio
faster rápido | please porfa | puchar pulsa | puchá pulsa | púchale pulsa | puchale pulsa | puchalo pulsa
muvea mueve | muvéalo muévelo | muvealo muévelo | parquéalo ponlo | parquealo ponlo | chequea mira
més más | dreta derecha | esquerra izquierda | amunt arriba | avall abajo | ràpid rápido | rapid rápido
lent lento | fort fuerte | suau suave | posa pon | agafa coge | deixa deja | prem pulsa | gràcies gracias
molt mucho | endavant adelante | perfecte perfecto | martell martillo | clau llave | anglesa inglesa
caixa caja | prestatge estante | taula mesa | cub cubo | tornavís destornillador | massa demasiado
máis más | moito mucho | dereita derecha | abaixo abajo | colle coge | grazas gracias | ben bien | xa ya
iso eso | isto esto | martelo martillo | chave llave | botão botón | prateleira estante | aperta aprieta
põe pon | pega coge | obrigado gracias | obrigada gracias | cima arriba | baixo abajo | direito derecho
isso eso | fin extremo | longe lejos | perto cerca | bom bien | perfeito perfecto | desfaz deshaz | desfaça deshaz | passou te_pasaste
devagarzinho despacito | pouquinho poquito | esquerdo izquierda
haga haz | deshaga deshaz | ponga pon | tenga ten | salga sal | vaya ve | detenga para
deténgase detente | detengase detente | utilice usa | use usa | suelte suelta | traiga trae
""",
}
# Phrases of several words said as one word or as another phrase ("screw driver", "a way from",
# "slow her" for "slower" in dictation; «en plan» a filler; "pick up the pace" = faster).
_RESPELL_PHRASES = {
    "en": """
screw driver = screwdriver | screw-driver = screwdriver | to wards = towards | to ward = toward
a way from = away from | up wards = upwards | down wards = downwards | for ward = forward
left wards = leftwards | right wards = rightwards | some what = somewhat
pick up the pace = faster | step on it = faster | get a move on = hurry up | chop chop = faster
floor it = much faster | gun it = much faster | take it slow = slower | slow your roll = slower
smack dab = | right smack = | bang on = perfect | spot on = perfect | on point = perfect
no cap = | for real = | fr fr = | to be honest = | not gonna lie = | you know = | i mean it =
a whole heap = a whole lot | whole heap = a whole lot | a good bit = a lot | a good ways = a lot
a right smart = a lot | a mite = a tiny bit | a lick = a bit | a tick = a tiny bit
fine increment = a tiny bit | fine step = a tiny bit | tiny step = a tiny bit | micro step = a tiny bit
small increment = a little | small step = a little | little step = a little | small move = a little
minor step = a little | large step = a lot | big step = a lot | large increment = a lot | big increment = a lot
big move = a lot | large move = a lot | coarse step = a lot | coarse increment = a lot | big jump = a lot
maximum step = very much | max step = very much | full step = very much | maximum increment = very much
one more increment = more | another increment = more | one more step = more | another step = more
home pose = home position | home posture = home position | rest position = home position
that'll work = that'll do | that will work = that'll do | good enough = good | that works = that'll do
hol' up = hold up | hol up = hold up | hang on = wait | hold on = wait | whoa there = whoa
to left = to the left | to right = to the right | at left = to the left | at right = to the right
at the left = to the left | at the right = to the right | on left = to the left | on right = to the right
to port = to the left | to starboard = to the right | port side = left side | starboard side = right side
boom up = up | boom down = down | hoist up = up | lower away = down | dolly in = closer | dolly out = further
super duper = | easy does it = gently | get a wiggle on = faster | put your foot down = faster | pump the brakes = slower | rein it in = slower
lighten up = gentler | clamp down = harder | bear down = harder | quite a bit = a lot
a click = a notch | get cracking = faster | it is = it's | that is = that's | you are = you're | you have = you've | that will = that'll
there is = there's | you will = you'll | it will = it'll | we are = we're | ought to = should | lil' ol' = tiny | lil ol = tiny
do the needful and = | aaram se = slowly | aram se = slowly
toward the operator = towards me | towards the operator = towards me | away from the operator = away from me
to the operator = to me | the end effector = it | the effector = it | the robot arm = it | the arm = it
set user to = switch user to | set the user to = switch the user to | make you = | mek yuh = | mek you =
bless up = | fi mi = for me | fi me = for me | can help me = help me | dan dat = than that | nuh so = not so
a di = at the | a the = at the | very little = a tiny bit | very slightly = a tiny bit | ever so slightly = a tiny bit
you've put it too = it's too | you put it too = it's too | you've moved it too = it's too
you've left it too = it's too | you have put it too = it's too | you moved it too = it's too
a right lot = a lot | a reyt lot = a lot | hard out = very much | nobbut a = a
eh up = | ey up = | ag no man = | ag man = | there's lovely = | there's tidy = | a gnat's whisker = a tiny bit
a gnat's = a tiny bit | more little = a little more | more a little = a little more | more small = a little more |
get on with it = hurry up | get on wi it = hurry up | there's a good boy = | there's a good girl =
there's a good lad = | there's a good lass = | there's a good robot = | that's a good boy =
the tiniest bit = a tiny bit | the slightest bit = a tiny bit | only a little = a little | can or not = | or not = | can anot = | still more = even more | still much more = even much more
""",
    "es": """
en plan = | o sea que = | a todo gas = mucho más rápido | a toda máquina = mucho más rápido
a toda mecha = mucho más rápido | a todo trapo = mucho más rápido | a toda velocidad = mucho más rápido
a full = mucho más rápido | muy poquito = un poquito | muy poco = un poquito
a la left = a la izquierda | a la right = a la derecha | pa' la left = a la izquierda | pa' la right = a la derecha
pura vida = genial | de puta madre = genial | ya po = ya | vaya pues = vale | al tiro = | no manches = |
ya pues = ya | de ley = | qué bolá = | se pasó = te pasaste | se paso = te pasaste | se ha pasado = te has pasado
se fue = te fuiste | lo has dejado = está | la has dejado = está | lo dejaste = está | la dejaste = está
ha quedado = está | lo dejó = está | a home = a casa | al home = a casa | un jartón = un montón | una mica = un poco | una miqueta = un poquito
un poc = un poco | si us plau = por favor | cap al fons = al fondo
més a prop = más cerca | més lluny = más lejos | um pouco = un poco | um pouquinho = un poquito
para cima = para arriba | para baixo = para abajo | se faz favor = por favor | faz favor = por favor
se te va = está | se te está yendo = está | se te esta yendo = está | bem mais = mucho más | muito mais = mucho más | um pouco mais = un poco más | tá bom = está bien
está bom = está bien | mais para = más hacia | paso pequeño = un poco | paso corto = un poco | paso fino = un poquito | paso grande = mucho | paso largo = mucho | con calma = más despacio | con calmita = más despacio | sin prisa = más despacio
sin apuro = más despacio | de una = | a ver si = | tú sabes = | ya sabes = | la verdad = | por fa = porfa
""",
}


# ---------------------------------------------------------------------------------------------
# The one table of each class of spoken variant the readings act on (variants.py) and the fallback's
# respelling asks about (above, `respell`): owned here, imported there.

# dictation homophones (never "no" / "know": a negation is never touched)
HOMOPHONES = {"write": "right", "rite": "right", "wright": "right", "hire": "higher", "hyer": "higher",
              "lefft": "left", "weigh": "away", "hear": "here", "their": "there", "they're": "there",
              "fore": "forward", "frontwards": "forward", "closeup": "closer"}
# English words written cut with an apostrophe after them ("o' the table", "wi' it", "an' then")
ENGLISH_CUTS = {"o": "of", "wi": "with", "an": "and", "fo": "for", "ta": "to", "ov": "of"}
# Spanish words whose final consonant speakers drop, written with or without an apostrophe
SPANISH_CUTS = {"pa": "para", "na": "nada", "mu": "muy", "to": "todo", "toa": "toda", "pue": "pues", "ta": "está",
                "toy": "estoy", "tamos": "estamos", "tá": "está", "tas": "estás", "onde": "donde", "nomá": "nomás"}
# Everyday and regional amount words (words separated by spaces) and the grammar's hedge of the
# same size (docs/language.md, "Hedge words: one level each"): the readings take one as its hedge
# beside a word of the request (variants.py), the respelling reads the phrases, slots.py's sizes the
# single words.
AMOUNT_HEDGES = {
    "en": {"plenty": "a lot", "a bunch": "a lot", "a heap": "a lot", "a fair bit": "a lot", "a good deal": "a lot",
           "a great deal": "very much", "a ways": "a lot", "a titch": "a tiny bit", "a scooch": "a tiny bit",
           "a speck": "a tiny bit", "a whisker": "a tiny bit", "a smidgeon": "a smidgen", "a wee tad": "a tiny bit",
           "a lil bit": "a little bit", "a lil": "a little", "lil bit": "a little bit", "a teensy bit": "a tiny bit",
           "a teeny tiny bit": "a tiny bit", "a little ol bit": "a tiny bit", "a lil ol bit": "a tiny bit",
           "a tiny tiny bit": "a tiny bit", "loads and loads": "a whole lot", "tons": "a lot", "a mile": "a lot",
           "a gnat's whisker": "a tiny bit", "a cat's whisker": "a tiny bit", "a skoosh": "a tiny bit",
           "a nudge": "a bit"},
    "es": {"mazo": "mucho", "burda": "mucho", "un huevo": "mucho", "un chingo": "mucho", "un chingo de": "mucho",
           "una pila": "mucho", "pila": "mucho", "un resto": "mucho", "cantidad": "mucho", "un mundo": "mucho",
           "una jartá": "muchísimo", "una jarta": "muchísimo", "un montonazo": "muchísimo",
           "un pelín de nada": "un poquitito", "un chiquitín": "un poquitito", "un chispito": "un poquitito",
           "una chispita": "un poquitito", "un chispa": "un poquitito", "una chispa": "un poquitito",
           "una mijita": "un poquitito", "una miaja": "un poco", "una migaja": "un poquitito",
           "un pelo de rana": "un poquitito", "un tris": "un poquitito", "una nadita": "un poquitito",
           "un pellizco": "un poquitito", "mogollón": "mucho", "un mogollón": "mucho",
           "una miajita": "un poquito", "una miajica": "un poquito", "una miqueta": "un poquito"},
}
_LARGE_HEDGES = frozenset({"a lot", "a whole lot", "mucho", "muchísimo"})


def amount_words() -> frozenset[str]:
    """The single amount words of `AMOUNT_HEDGES` whose hedge is large ("bunch", «mazo»; slots.py's
    large sizes: every single word there is one)."""
    return frozenset(w for table in AMOUNT_HEDGES.values() for w, hedge in table.items()
                     if " " not in w and hedge in _LARGE_HEDGES)


def _respell_table(text: str) -> dict[str, tuple[str, ...]]:
    out = {}
    for line in text.splitlines():
        for pair in line.split("|"):
            if pair.strip():
                word, target = pair.split()
                out[word] = tuple(target.split("_"))
    return out


def _phrase_table(text: str) -> dict[tuple[str, ...], tuple[str, ...]]:
    out = {}
    for line in text.splitlines():
        for pair in line.split("|"):
            if "=" in pair:
                said, meant = pair.split("=")
                out[tuple(said.split())] = tuple(meant.split())
    return out


# the cuts whose full word is none of the grammar's («toy» estoy, «onde» donde): only the readings'
# later steps read those (an edge tag «¿estamos?», a word that says something), never a respelling
_CUTS_READ_LATER = frozenset({"toa", "toy", "tamos", "onde"})
VARIETY_SPELLINGS = {lang: {**{w: tuple(t.split()) for w, t in shared.items() if w not in _CUTS_READ_LATER},
                            **_respell_table(_RESPELL[lang])}
                     for lang, shared in (("en", {**HOMOPHONES, **{w + "'": t for w, t in ENGLISH_CUTS.items()}}),
                                          ("es", SPANISH_CUTS))}     # the varieties' (above)
RESPELLINGS = {lang: {**VARIETY_SPELLINGS[lang], **{w: tuple(t.split()) for w, t in chat.items()}}
               for lang, chat in (("en", CHAT_EN), ("es", CHAT_ES))}                 # … and chat's
# … and the chat spellings of one word, as near-synonyms of the search (English first: "k" is "ok")
CHAT_SYNONYMS = {w: (t,) for chat in (CHAT_ES, CHAT_EN) for w, t in chat.items() if " " not in t}
RESPELLED_PHRASES = {lang: {**{tuple(said.split()): tuple(meant.split()) for said, meant in AMOUNT_HEDGES[lang].items()
                              if " " in said}, **_phrase_table(t)} for lang, t in _RESPELL_PHRASES.items()}


# Regional diminutive endings (-iño Galician, -ico Caribbean and Aragonese, -illo Andalusian, -ín
# Asturian, -uco Cantabrian, -ete), longest first: the word without one, and its base's endings.
# English sounds a speaker's first language or age swaps: b for p (Arabic has no /p/: "bick ub",
# "blease"), v and w (Russian, Hindi: "wery", "vait"), w for r and l (a child's "wight", "weft",
# "pwease").
_EN_SOUNDS = (("b", "p"), ("v", "w"), ("w", "v"), ("w", "r"), ("w", "l"))
_DIMINUTIVE_ENDS = ("itiño", "itiña", "inguito", "inguita", "ingo", "inga", "ingos", "ingas", "ecito", "ecita", "ecitos", "ecitas", "itito", "itita", "cito", "cita",
                    "citos", "citas", "itos", "itas", "ito", "ita", "iño", "iña", "iños", "iñas", "ico", "ica",
                    "icos", "icas", "illo", "illa", "illos", "illas", "ín", "ina", "uco", "uca", "ete", "eta")
_STEM_FIX = (("qu", "c"), ("gu", "g"), ("c", "z"))
# One letter for another as Spanish is spelt by ear across regions: seseo and ceceo, yeísmo,
# b / v, a silent h, chat k, lambdacism (Caribbean "pol favol"), j / g.
_ES_SOUNDS = (("s", "c"), ("s", "z"), ("z", "s"), ("c", "s"), ("z", "c"), ("c", "z"), ("ll", "y"), ("y", "ll"),
              ("b", "v"), ("v", "b"), ("h", ""), ("k", "c"), ("k", "qu"), ("j", "g"), ("g", "j"), ("l", "r"),
              ("i", "y"), ("x", "j"))


def respelling_candidates(word: str, lang: str) -> list[str]:
    """Forms `word` (lower case, apostrophes as typed) may be a regional or spoken spelling of, most
    likely first; the caller keeps the first that is a word fbcli knows (a rule, not a list: the
    table `RESPELLINGS` is tried before these)."""
    core = word.strip("'")
    if not core.isalpha():
        return []
    out: list[str] = []
    if lang == "en":
        if not core.isascii():
            return []                                        # «'tá», «poquiño»: Spanish letters
        if core.endswith("in") and len(core) > 4:
            out.append(core + "g")                           # goin', crushin -> going, crushing
        if core.endswith(("ah", "uh")) and len(core) > 4:
            out.append(core[:-2] + "er")                     # fastah, closuh -> faster, closer
        if core.endswith("a") and len(core) > 4:
            out.append(core[:-1] + "er")
        if len(core) >= 3:
            out += [core + "t", core + "d"]                  # lef, behin -> left, behind
        if core[:1] == "d" and len(core) > 2:
            out.append("th" + core[1:])                      # dat, dem -> that, them
        if core[:1] == "t" and core[1:2] != "h" and len(core) > 2:
            out.append("th" + core[1:])                      # tink, tree -> think, three
        if word.startswith("'"):
            out += ["th" + core, "a" + core, "be" + core]    # 'em, 'bout, 'cause
        if core[:1] == "z" and len(core) >= 2:
            out.append("th" + core[1:])                      # ze, zat, zis (Russian, German, French speakers)
        for a, b in _EN_SOUNDS:                              # one sound for another, as learners and children say it
            i = core.find(a)
            while i >= 0:
                out.append(core[:i] + b + core[i + len(a):])
                i = core.find(a, i + 1)
        return [w for w in out if w != core]
    if word.startswith("'"):
        out += ["es" + core, "a" + core]                     # 'tá, 'toy -> está, estoy
    if word.endswith("'") or (len(core) <= 3 and not core.endswith("s")):
        out += [core + "s", core + "z", core + "d"]          # má', ve', verdá' -> más, vez, verdad
    for end, full in (("ao", "ado"), ("aa", "ada"), ("ío", "ido"), ("ía", "ida"), ("aos", "ados"),
                      ("ús", "udo"), ("úa", "uda")):
        if core.endswith(end) and len(core) > len(end) + 1:
            out.append(core[:-len(end)] + full)              # pasao, caío -> pasado, caído
    for end in _DIMINUTIVE_ENDS:
        if core.endswith(end) and len(core) > len(end) + 2:
            stem = core[:-len(end)]
            plural = "s" if end.endswith("s") else ""
            for s in [stem] + [stem[:-len(a)] + b for a, b in _STEM_FIX if stem.endswith(a)]:
                out += [s + "o" + plural, s + "a" + plural, s + "e" + plural, s + plural, s + "í"]
            break
    for a, b in _ES_SOUNDS:
        i = core.find(a)
        while i >= 0:
            out.append(core[:i] + b + core[i + len(a):])
            i = core.find(a, i + 1)
    if core.endswith(("quelo", "quela", "quele", "que", "quen")):     # acérquelo -> acércalo (usted)
        i = core.rfind("que")
        out.append(core[:i] + "ca" + core[i + 3:])
    if core.endswith(("guelo", "guela", "gue")):
        i = core.rfind("gue")
        out.append(core[:i] + "ga" + core[i + 3:])
    return [w for w in dict.fromkeys(out) if w != core]


_TOKEN = re.compile(r"\d+(?:[.,]\d+)*|'?[^\W\d_]+(?:'[^\W\d_]+)*'?|\S")
_DETERMINERS = frozenset("the a an this that my your his her its our their some any one".split())
_SMALL_SAID = {"en": frozenset("small little likkle tiny bit wee".split()),
               "es": frozenset("poco poquito pelín chin chiquito".split())}
_LARGE_SAID = {"en": frozenset("much lots plenty nuff loads heaps lot".split()),
               "es": frozenset("mucho montón harto bastante".split())}
_TINY = {"en": ["a", "tiny", "bit"], "es": ["un", "poquito"]}
_VERY_MUCH = {"en": ["much", "much"], "es": ["muchísimo"]}
_MANNER = {"en": frozenset("quick fast slow slowly quickly tight hard soft gentle gently high low far close near "
                          "left right up down".split()),
           "es": frozenset("rápido rapido despacio lento suave fuerte alto bajo lejos cerca arriba abajo".split())}
_MUCH = {"en": ["much"], "es": ["mucho", "más"]}
_COPULA_NEXT = frozenset("nice good great fine perfect right ok okay too so very way much fast slow high low far "
                         "close hard soft tight better lovely spot".split())
_COMPLAINT_NEXT = frozenset("too so very don dey be good fine never remain reach".split())
_PRONOUN_SUBJECTS = frozenset("you we i e it they".split())
_TWO_TO = frozenset("the me my your his her its our their".split())
_TWO_TOO = frozenset("fast slow quick high low far close near hard soft tight loose much strong weak big "
                     "little rough gentle".split())
_PARTICLES = frozenset("down up off over out back in on away".split())


def respell(text: str, lang: str, spelled, native, known=None) -> tuple[str, int]:
    """`text` with its words respelled as the grammar spells them, in `lang`: `spelled(word)` gives
    the form fbcli knows for a candidate (None: not a word it knows), `native(word)` whether a word
    is already one of `lang`'s (never touched). Then word joins and splits ("screw driver", "alittle"),
    dictation's "slow her" (slower), a word said twice for its degree ("small small" a tiny bit,
    "quick quick" much quicker), West African "am" (it) after a verb, "small" as a hedge. Returns
    the text (`text` itself when nothing changes) and how many words respelled were words fbcli
    knows in no language (`known(word)`: how the caller tells which language's spelling it is)."""
    tokens = _TOKEN.findall(text)
    table, phrases = RESPELLINGS.get(lang, {}), RESPELLED_PHRASES.get(lang, {})
    out: list[str] = []
    for tok in _phrases_said(tokens, phrases):
        word = tok.lower()
        new = None
        head, cut, rest = word.partition("'")
        if (word[:1].isalpha() or word[:1] == "'") and not native(word):
            if cut and rest and head in _ELIDED.get(lang, {}) and (native(rest) or native("h" + rest)):
                new = [_ELIDED[lang][head], rest if native(rest) else "h" + rest]     # t'shelf, d'aquí, t'as
            elif word in table or word.strip("'") in table:
                new = list(table.get(word) or table[word.strip("'")])
            elif known is None or not known(word):          # rules only for a word of no language
                new = next(([form] for form in map(spelled, respelling_candidates(word, lang)) if form), None)
                if new is None and lang == "en" and len(word) >= 5 and word.isalpha():
                    new = _split(word, native)
        out += [tok] if new is None else new
    out = _phrases_said(out, phrases)                        # a phrase the respelt words make: «mu' poquito»
    words = _phrases_rules(out, lang, native, known)
    if words == tokens:
        return text, 0
    left = {w.lower() for w in words}                        # the words of no language this respelling read
    hits = sum(1 for t in tokens if t.strip("'")[:1].isalpha() and t.lower() not in left
               and (known is None or not known(t.lower())))
    return " ".join(words), hits


_GLUED = frozenset("a the to of in on it more bit little lot".split())
# A function word cut to its first letter and glued to the next word with an apostrophe: Yorkshire
# and Lancashire "t'" (the: "put t'hammer on t'shelf"), Spanish «d'» (de: «sal d'aquí»), «t'» (te:
# «t'as pasao», te has; an h the speaker drops is put back).
_ELIDED = {"en": {"t": "the"}, "es": {"d": "de", "t": "te"}}
# Portuguese articles and contractions before a noun, as a Brazilian's portuñol says them («coloca o
# martillo», «pone el destornillador no centro de la mesa»): Spanish's, only right before a noun.
_PT_ARTICLES = {"o": ["el"], "os": ["los"], "no": ["en", "el"], "na": ["en", "la"], "nos": ["en", "los"],
                "nas": ["en", "las"], "do": ["del"], "da": ["de", "la"], "ao": ["al"]}
_NOUNS_ES = frozenset("""cubo bloque martillo destornillador llave alicates tenazas estante estantería repisa balda
mesa caja botón centro medio fondo borde lado esquina extremo""".split())


def _phrases_said(words: list[str], phrases) -> list[str]:
    out, i = [], 0
    while i < len(words):
        low = [w.lower() for w in words[i:i + 5]]
        for size in (5, 4, 3, 2):
            meant = phrases.get(tuple(low[:size]))
            if meant is not None and len(low) >= size:
                out += list(meant)
                i += size
                break
        else:
            out.append(words[i])
            i += 1
    return out


def _split(word: str, native) -> list[str] | None:
    """An unknown English word that is a function word of the grammar run into another ("alittle",
    "tothe", "moreto"; never a Spanish verb and its clitics: «levantame»)."""
    for k in range(1, len(word)):
        a, b = word[:k], word[k:]
        if (a in _GLUED or b in _GLUED) and len(b) >= 2 and native(a) and native(b):
            return [a, b]
    return None


# Axes as robot people name them (world frame: x to the operator's right, y away from the
# operator, z up): "+x", "x+", "positive z", "negative x", "minus y", «x positivo», «eje z negativo»;
# and "increment / decrement" an axis. Public: the readings read a signed axis exactly from them
# (variants.py), the respelling asks about the rest.
AXIS_SIGNS = {"en": {"+": 1, "plus": 1, "positive": 1, "pos": 1, "increment": 1, "increase": 1, "-": -1,
                 "minus": -1, "negative": -1, "neg": -1, "decrement": -1, "decrease": -1},
          "es": {"+": 1, "positivo": 1, "positiva": 1, "más": 1, "-": -1, "negativo": -1, "negativa": -1,
                 "menos": -1}}
AXIS_WORDS = {"en": {("x", 1): ["to", "the", "right"], ("x", -1): ["to", "the", "left"], ("y", 1): ["further"], ("y", -1): ["closer"],
                      ("z", 1): ["up"], ("z", -1): ["down"]},
               "es": {("x", 1): ["a", "la", "derecha"], ("x", -1): ["a", "la", "izquierda"],
                      ("y", 1): ["más", "lejos"], ("y", -1): ["más", "cerca"], ("z", 1): ["arriba"],
                      ("z", -1): ["abajo"]}}
AXIS_LEAD = frozenset("in along on toward towards en sobre hacia eje axis the el".split())


def _axes(words: list[str], lang: str) -> list[str]:
    """`words` with each signed axis ("+x", "negative z", «y negativo») as the direction it names."""
    out: list[str] = []
    i, n = 0, len(words)
    low = [w.lower() for w in words]
    signs = AXIS_SIGNS.get(lang, AXIS_SIGNS["en"])
    while i < n:
        j = i
        while j < n and low[j] in AXIS_LEAD:
            j += 1
        found = None
        if j + 1 < n and low[j] in signs and low[j + 1] in ("x", "y", "z"):
            found = (low[j + 1], signs[low[j]], j + 2)
        elif j + 1 < n and low[j] in ("x", "y", "z") and low[j + 1] in signs:
            found = (low[j], signs[low[j + 1]], j + 2)
        if found is None:
            if low[i] in ("x", "y", "z") and i + 1 < n and low[i + 1] in ("is", "está", "esta"):
                out.append("it" if lang == "en" else "")
                i += 1
                continue
            out.append(words[i])
            i += 1
            continue
        axis, sign, i = found
        out += AXIS_WORDS[lang if lang in AXIS_WORDS else "en"][(axis, sign)]
    return [w for w in out if w]


# English without articles (speakers of Chinese, Japanese, Korean, Slavic languages, Hindi): "bring
# cube to table far end" = "bring the cube to the far end of the table".
_NOUNS = frozenset("cube hammer wrench spanner screwdriver button table shelf box bin block pliers".split())
_REGIONS = (("far", "end"), ("left", "end"), ("right", "end"), ("other", "end"), ("near", "end"), ("left", "side"),
            ("right", "side"), ("middle",), ("centre",), ("center",), ("end",), ("edge",), ("corner",))
_DETERMINED = _DETERMINERS | frozenset("the di de da teh an".split())


def _articles(words: list[str]) -> list[str]:
    out: list[str] = []
    i, n = 0, len(words)
    while i < n:
        w = words[i].lower()
        if w == "table":
            for region in _REGIONS:
                if tuple(x.lower() for x in words[i + 1:i + 1 + len(region)]) == region:
                    if out and out[-1].lower() == "the":
                        out.pop()
                    out += ["the", *region, "of", "the", "table"]     # table far end
                    i += 1 + len(region)
                    break
            else:
                region = None
            if region is not None:
                continue
        if w in _NOUNS and not (out and (out[-1].lower() in _DETERMINED or out[-1].lower() in _NOUNS)):
            out.append("the")
        out.append(words[i])
        i += 1
    return out


_COURTEOUS = frozenset("please pls now ok okay so then and kindly you can could would".split())
_GIVE_TO = frozenset("me us".split())


def _object_first(words: list[str]) -> list[str]:
    """An object said before its verb (learners whose languages put it first: "the hammer please
    give me", "the cube to put on the shelf"): the verb first, then the object, as English says it."""
    low = [w.lower() for w in words]
    i = 0
    while i < len(low) and low[i] in _COURTEOUS:
        i += 1
    k = i + (i < len(low) and low[i] in _DETERMINED)
    if k >= len(low) or low[k] not in _NOUNS:
        return words
    v = k + 1
    between = []
    while v < len(low) and (low[v] in _COURTEOUS or low[v] == "to"):
        between.append(v)
        v += 1
    if v >= len(low) or not is_verb(low[v]) or (v + 1 < len(low) and low[v + 1] in _DETERMINED | _NOUNS | {"it"}
                                                 and low[v + 1] not in _GIVE_TO):
        return words
    np = words[i:k + 1] if k > i else ["the", words[k]]
    lead = words[:i] + [words[j] for j in between if low[j] != "to"]
    verb, rest = words[v], words[v + 1:]
    if rest and rest[0].lower() in _GIVE_TO:
        return lead + [verb, rest[0]] + np + rest[1:]
    return lead + [verb] + np + rest


def _phrases_rules(words: list[str], lang: str, native, known=None) -> list[str]:
    words = _axes(words, lang)
    if lang == "en":
        words = _articles(_object_first(words))
    out: list[str] = []
    i = 0
    n = len(words)
    while i < n:
        w = words[i].lower()
        nxt = words[i + 1].lower() if i + 1 < n else ""
        after = words[i + 2].lower() if i + 2 < n else ""
        if (lang == "en" and (w, nxt) == ("hold", "up") and not (after[:1].isalnum())
                and (not out or not out[-1][:1].isalnum())):
            out.append("wait")                                # "hold up!" alone: wait (hold it up: lift)
            i += 2
            continue
        if (nxt and w.isalpha() and nxt.isalpha() and known is not None and not (known(w) and known(nxt))
                and known(w + nxt) and native(w + nxt)):
            out.append(w + nxt)                               # screw driver, to wards
            i += 2
            continue
        if (lang == "en" and nxt in ("her", "'er", "er") and after not in _PARTICLES
                and native(w) and (native(w + "er") or native(w + "r"))):
            out.append(w + "er" if native(w + "er") else w + "r")        # slow her -> slower
            i += 2
            continue
        if lang == "en" and w in ("two", "tu", "2") and nxt in _TWO_TO:
            out.append("to")                                  # dictation: "two the left"
            i += 1
            continue
        if lang == "en" and w in ("two", "2") and nxt in _TWO_TOO:
            out.append("too")                                 # "that was two fast"
            i += 1
            continue
        if nxt == w and w.isalpha():                          # a word said twice: its degree
            j = i
            while j < n and words[j].lower() == w:
                j += 1
            if w in _SMALL_SAID.get(lang, ()):
                out += _TINY[lang]
                i = j
                continue
            if w in _LARGE_SAID.get(lang, ()):
                out += _VERY_MUCH[lang]
                i = j
                continue
            if w in _MANNER.get(lang, ()):
                out += _MUCH[lang] + [w]                      # quick quick, tight tight: much more
                i = j
                continue
        if lang == "en" and w == "e" and (not out or not out[-1][:1].isalnum()) and nxt.isalpha():
            out.append("it's" if nxt in _COMPLAINT_NEXT else "it")     # e too high (West African: it)
            i += 1
            continue
        if (lang == "en" and w in ("that", "it", "this") and nxt in _COPULA_NEXT
                and (not out or not out[-1][:1].isalnum())):
            out.append(w + "'s")                              # a copula left out: "that nice", "it too high"
            i += 1
            continue
        if lang == "en" and w == "nuh":                        # Caribbean: "don't" before a verb, a tag at the end
            if not nxt or not nxt[:1].isalnum():
                i += 1
                continue
            out.append("don't")
            i += 1
            continue
        if lang == "en" and w == "o" and (not nxt or not nxt[:1].isalnum()) and out:
            i += 1                                            # a final "o" (West African): a tag
            continue
        if lang == "en" and w in ("dey", "don") and out and out[-1].lower() in _PRONOUN_SUBJECTS:
            out.append("have" if w == "don" else "are")       # you dey go, you don pass (West African)
            i += 1
            continue
        if lang == "en" and w == "am" and out and out[-1].lower() not in ("i", "i'm", "am"):
            out.append("it")                                  # shift am, carry am (West African)
            i += 1
            continue
        if lang == "en" and w == "small" and not (out and out[-1].lower() in _DETERMINERS):
            if nxt in ("bit", "amount"):
                out += ["a", "little"]
                i += 1
                continue
            if not nxt or not nxt.isalpha() or not native(nxt) or nxt in ("more", "to", "for", "less"):
                out += ["a", "little"]                        # small more, softer small (West African)
                i += 1
                continue
        if (lang == "es" and w == "no" and nxt.isalpha() and not native(nxt) and nxt[-1:] in "ae"
                and native(nxt + "s")):
            out += [words[i], nxt + "s"]                      # usted's «no apriete»: tú's «no aprietes»
            i += 2
            continue
        if (lang == "es" and w in _PT_ARTICLES and nxt in _NOUNS_ES and out and out[-1][:1].isalpha()
                and (w != "no" or out[-1].lower() in _NOUNS_ES or is_verb(out[-1].lower()))):
            out += _PT_ARTICLES[w]                            # coloca o martillo, no centro de la mesa
            i += 1
            continue
        if lang == "en" and w == "some" and (not nxt or not nxt.isalpha()) and out and out[-1].lower() in _PARTICLES | {
                "higher", "lower", "further", "closer", "faster", "slower", "left", "right"}:
            out += ["a", "bit"]                               # drop it down some
            i += 1
            continue
        out.append(words[i])
        i += 1
    return out


_NUMBER = re.compile(r"\d+(?:[.,]\d+)?$")


class Respeller:
    """`respell` over one grammar's vocabulary (a `Vocabulary`, vocab.py), both languages: the
    readings' respelling step (readings.py) asks it for the utterance in the grammar's spelling of
    its speaker's variety; what that reads is only ever asked about (fallback.py)."""

    def __init__(self, vocab):
        self._vocab = vocab
        self._by_fold: dict[str, dict[str, str]] = {"en": {}, "es": {}}
        for spelt, terminals in vocab.by_spelling.items():
            for t in terminals:
                for lang in ((lang_of(t),) if lang_of(t) else ("en", "es")):
                    self._by_fold[lang].setdefault(fold(spelt), spelt)

    def spelled(self, lang: str):
        """The grammar's own spelling of a word in `lang` (a respelling rule's candidate must be one:
        "plan" is not "plant", a near-synonym of the lexicon), else None."""
        by_fold = self._by_fold[lang]
        return lambda word: by_fold.get(fold(word))

    def native(self, lang: str):
        """Whether a word is already one of `lang`'s (the grammar's, the lexicon's, a number)."""
        by_spelling = self._vocab.by_spelling

        def native(word: str) -> bool:
            low = word.lower()
            if low in SYNONYMS or low in CHAT_SYNONYMS or low in FILLERS or _NUMBER.match(low):
                return True
            return any((lang_of(t) or lang) == lang for t in by_spelling.get(low, ()))
        return native

    def __call__(self, text: str) -> str | None:
        """`text` (the normaliser's apostrophes) respelt in the variety most of its unknown words are
        of (ties: the language its known words say), or None when no word is respelt."""
        guessed = self._vocab.guess_lang(text)
        known = lambda w: w.lower() in self._vocab.by_spelling     # noqa: E731 - a word of either language
        tried = [respell(text, lang, self.spelled(lang), self.native(lang), known) + (lang == guessed,)
                 for lang in (guessed, "es" if guessed == "en" else "en")]
        other, _, _ = max(tried, key=lambda t: (t[1], t[2]))
        return None if other == text else other
