"""Near-synonyms of the grammar's words, both languages, for the nearest-sentence fallback.

`SYNONYMS` maps a word the grammar does not know (lower case, accents as typed and without) to
the in-grammar words it may stand for; substituting one costs `SYNONYM_COST`. `FILLERS` are words
people put into an utterance that carry no meaning for the robot: deleting one is cheap;
`MEANING_WORDS` turn a meaning around: deleting one is never allowed.
"""
from __future__ import annotations

import unicodedata

SYNONYM_COST = 0.35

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
teensy tiny | plz please | pls please | plis please | thx thanks | ty thanks | thankyou thanks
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
jog nudge | swing move | steer move | guide move | transport move | shuffle scoot | sidle scoot
heave lift | hike raise | plonk put | plop put | bung put | slot put | tuck put | settle put
clutch grip | squish squash | quicken faster | slacken loosen | soften gentler
# English: directions, amounts, speed and force words
lefter left | righter right | upper higher | taller higher | deeper lower | nearby near
fractionally slightly | minutely slightly | hardly barely | moderately somewhat | minuscule tiny
mini tiny | whit bit | iota bit | speck bit | sliver hair | alot lot | abit bit | alil little | lill little
rapid quick | brisk quick | briskly quickly | hastily quickly | hurriedly quickly | zippy quick
zippier faster | nippier faster | peppier faster | brisker faster | sluggish slow | sluggishly slowly
lazily slowly | unhurried slow | forceful hard | powerful strong | powerfully strongly
vigorously strongly | delicate gentle | softer softer | mils mm
# English: hedges writers read at different levels (the grammar may ask rather than act on them)
tad bit | touch bit | wee little | tiniest tiny
# English: typed shorthand
u you | ur your | k okay | kk okay | yea yeah | thnx thanks | thanx thanks | tysm thanks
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
# Spanish: typed shorthand
xfa porfa | xfavor porfa | porfavor porfa | grax gracias | oka vale | okis vale | sip sí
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
rojo roja azul verde amarillo amarilla negro negra blanco blanca gris naranja grande pequeño pequeña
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
