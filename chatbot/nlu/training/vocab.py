"""The words of the generated command treebank: the default house and well beyond it.

Place and thing names are written with spaces where they are compounds in UD
("living room" = living/compound + room); the last word is the head.
Later evaluation uses RoboCup@Home GPSR-style commands written by others, so the lists
reach past the default house on purpose.
"""

from __future__ import annotations

# verb is re-exported: the clause builders make irregular verbs with vocab.verb(...)
from chatbot.nlu.training.words import Verb
from chatbot.nlu.training.words import verb as verb

ROOMS = (
    "study", "kitchen", "dining room", "living room", "bedroom", "guest bedroom",
    "bathroom", "hallway", "office", "corridor", "entrance", "garage", "lobby",
    "laundry room", "pantry", "balcony", "hall", "toilet", "nursery", "playroom",
)
FURNITURE = (
    "kitchen table", "cupboard", "fridge", "refrigerator", "counter", "dining table",
    "living table", "sofa", "couch", "bookshelf", "desk", "bed", "nightstand", "wardrobe",
    "table", "shelf", "cabinet", "sink", "dishwasher", "coffee table", "side table",
    "armchair", "chair", "drawer", "closet", "bookcase", "tv stand", "dresser",
    "kitchen counter", "microwave", "oven", "stove", "bench", "trash bin", "bin",
    "end table", "kitchen cabinet", "storage rack", "cabinet door", "bedside table",
    "door", "window", "entrance door",
)
# (singular, plural); mass nouns have plural None
THINGS = (
    ("coke", "cokes"), ("pepsi", "pepsis"), ("beer", "beers"), ("water", None),
    ("juice", "juices"), ("milk", None), ("apple", "apples"), ("orange", "oranges"),
    ("banana", "bananas"), ("cup", "cups"), ("mug", "mugs"), ("bowl", "bowls"),
    ("plate", "plates"), ("book", "books"), ("remote", "remotes"), ("bottle", "bottles"),
    ("can", "cans"), ("sponge", "sponges"), ("glass", "glasses"), ("fork", "forks"),
    ("knife", "knives"), ("spoon", "spoons"), ("pear", "pears"), ("lemon", "lemons"),
    ("peach", "peaches"), ("plum", "plums"), ("strawberry", "strawberries"),
    ("towel", "towels"), ("phone", "phones"), ("pen", "pens"), ("notebook", "notebooks"),
    ("laptop", "laptops"), ("tray", "trays"), ("box", "boxes"), ("bag", "bags"),
    ("basket", "baskets"), ("toy", "toys"), ("ball", "balls"), ("pillow", "pillows"),
    ("blanket", "blankets"), ("newspaper", "newspapers"), ("magazine", "magazines"),
    ("cereal", None), ("chips", None), ("cookie", "cookies"), ("cracker", "crackers"),
    ("soap", None), ("cloth", "cloths"), ("dish", "dishes"), ("sprite", "sprites"),
    ("coffee", None), ("tea", None), ("soda", "sodas"), ("sandwich", "sandwiches"),
    ("snack", "snacks"), ("candy", None), ("noodles", None), ("sausage", "sausages"),
    ("pringles", None), ("biscuit", "biscuits"), ("pill", "pills"), ("key", "keys"),
    ("wallet", "wallets"), ("umbrella", "umbrellas"), ("hat", "hats"), ("shoe", "shoes"),
    ("jacket", "jackets"), ("lamp", "lamps"), ("candle", "candles"), ("vase", "vases"),
    ("paper", None), ("tissue", "tissues"), ("brush", "brushes"), ("jar", "jars"),
    ("pot", "pots"), ("pan", "pans"), ("kettle", "kettles"), ("carton", "cartons"),
    ("yogurt", "yogurts"), ("cheese", None), ("bread", None), ("egg", "eggs"),
    ("tomato", "tomatoes"), ("potato", "potatoes"), ("onion", "onions"),
    ("object", "objects"), ("item", "items"), ("thing", "things"), ("drink", "drinks"),
    ("fruit", "fruits"), ("food", None), ("container", "containers"), ("toothbrush", None),
)
# compound things: modifier + head (each word a noun; the first is compound)
COMPOUND_THINGS = (
    ("orange juice", None), ("apple juice", None), ("grape juice", None),
    ("chocolate drink", "chocolate drinks"), ("coke can", "coke cans"),
    ("water bottle", "water bottles"), ("coffee mug", "coffee mugs"),
    ("tea cup", "tea cups"), ("cereal box", "cereal boxes"), ("tennis ball", "tennis balls"),
    ("soup bowl", "soup bowls"), ("paper towel", "paper towels"), ("iced tea", None),
    ("tomato soup", None), ("cleaning stuff", None), ("dish soap", None),
    ("potato chips", None), ("teddy bear", "teddy bears"), ("tv remote", "tv remotes"),
)
CONTAINERS = ("can", "bottle", "glass", "cup", "box", "bag", "bowl", "carton", "jar", "mug",
              "plate", "pack", "piece", "slice")
CONTENTS = ("pepsi", "coke", "water", "juice", "milk", "beer", "coffee", "tea", "soda",
            "cereal", "chips", "cookies", "orange juice", "apple juice", "soup", "sprite",
            "crackers", "candy", "fruit", "cake", "bread", "pizza", "cheese", "grapes")
COLOURS = ("red", "blue", "green", "yellow", "white", "black", "orange", "pink", "purple",
           "brown", "grey", "gray")
SIZES = ("big", "small", "large", "little", "tall", "short", "heavy", "light", "empty",
         "full", "clean", "dirty", "cold", "hot", "new", "old", "fresh", "open", "round",
         "plastic", "wooden", "ripe")
SUPERLATIVES = (("biggest", "big"), ("smallest", "small"), ("heaviest", "heavy"),
                ("lightest", "light"), ("largest", "large"), ("tallest", "tall"),
                ("oldest", "old"), ("thinnest", "thin"))
ORDINALS = ("first", "second", "third", "last", "next")
NUMBERS = ("two", "three", "four", "five", "six", "2", "3", "4", "5", "ten", "one")
PEOPLE = (
    "Jamie", "Mary", "James", "Alex", "Lisa", "Adam", "Axel", "Chris", "Hunter", "Jack",
    "Max", "Paris", "Robin", "Olivia", "William", "Angel", "Charlie", "Francis", "Morgan",
    "Skyler", "Jordan", "Taylor", "Patricia", "Elizabeth", "John", "Michael", "Sarah",
    "Emma", "Daniel", "Sophia", "Tom", "Anna", "David", "Laura", "Peter", "Kevin", "Linda",
    "Mike", "Susan", "Noah", "Liam", "Mia", "Lucas", "Ben", "Eva", "Hannah", "Leo", "Zoe",
    "Oscar", "Ruby", "Sam", "Kate", "Emily", "Jessica", "Robert", "Amelia", "Harry",
    "Grace", "George", "Lily", "Jacob", "Chloe", "Ethan", "Isabella", "Ava", "Mason",
    "Ella", "Logan", "Nina", "Paul", "Rachel", "Simon", "Tina", "Victor", "Walter", "Yuki",
    "Ahmed", "Carlos", "Diego", "Fatima", "Hiro", "Ingrid", "Jonas", "Kenji", "Luca",
    "Maria", "Pedro", "Priya", "Rosa", "Sofia", "Omar", "Elena", "Marco", "Julia",
)
PERSON_NOUNS = (("person", "people"), ("man", "men"), ("woman", "women"), ("girl", "girls"),
                ("boy", "boys"), ("lady", "ladies"), ("guy", "guys"), ("guest", "guests"),
                ("child", "children"), ("kid", "kids"), ("visitor", "visitors"),
                ("friend", "friends"), ("mother", None), ("father", None), ("mom", None),
                ("dad", None), ("grandmother", None), ("grandfather", None),
                ("sister", None), ("brother", None), ("wife", None), ("husband", None),
                ("son", None), ("daughter", None), ("doctor", None), ("operator", None),
                ("owner", None), ("neighbour", None), ("neighbor", None), ("boss", None))
CLOTHES = ("shirt", "t-shirt", "jacket", "sweater", "hat", "cap", "dress", "coat",
           "blouse", "skirt")
PERSON_GESTURES = ("waving", "sitting", "standing", "lying", "pointing", "smiling")

# verbs that move a thing to someone and take a recipient without "to"
DITRANSITIVE = {"bring": verb("bring", "brought"), "give": verb("give", "gave"),
                "get": verb("get", "got"), "fetch": verb("fetch"), "hand": verb("hand"),
                "pass": verb("pass"), "grab": verb("grab"), "take": verb("take", "took"),
                "offer": verb("offer"), "serve": verb("serve")}
# verbs that move a thing, with a goal or source as obl
TRANSPORT = {"bring": DITRANSITIVE["bring"], "take": DITRANSITIVE["take"],
             "carry": verb("carry"), "deliver": verb("deliver"), "move": verb("move"),
             "give": DITRANSITIVE["give"], "hand": DITRANSITIVE["hand"],
             "get": DITRANSITIVE["get"], "fetch": DITRANSITIVE["fetch"],
             "transport": verb("transport"), "return": verb("return")}
GRASP = {"grasp": verb("grasp"), "grab": DITRANSITIVE["grab"], "get": DITRANSITIVE["get"],
         "take": DITRANSITIVE["take"], "fetch": DITRANSITIVE["fetch"], "hold": verb("hold"),
         "collect": verb("collect"), "retrieve": verb("retrieve")}
# verb + particle (compound:prt)
PARTICLE_VERBS = (("pick", "up"), ("take", "out"), ("put", "down"), ("put", "away"),
                  ("bring", "back"), ("take", "away"), ("throw", "away"), ("clean", "up"),
                  ("hand", "over"), ("pick", "out"))
PLACE = {"put": verb("put", "put"), "place": verb("place"), "leave": verb("leave", "left"),
         "set": verb("set", "set"), "drop": verb("drop"), "store": verb("store"),
         "throw": verb("throw", "threw"), "move": TRANSPORT["move"],
         "stack": verb("stack"), "arrange": verb("arrange")}
MOTION = {"go": verb("go", "went"), "move": TRANSPORT["move"], "navigate": verb("navigate"),
          "walk": verb("walk"), "drive": verb("drive", "drove"), "head": verb("head"),
          "come": verb("come", "came"), "return": TRANSPORT["return"],
          "proceed": verb("proceed"), "run": verb("run", "ran"), "hurry": verb("hurry")}
ENTER = {"enter": verb("enter"), "visit": verb("visit"), "leave": PLACE["leave"],
         "reach": verb("reach"), "explore": verb("explore"), "clean": verb("clean"),
         "tidy": verb("tidy"), "check": verb("check"), "inspect": verb("inspect")}
FIND = {"find": verb("find", "found"), "locate": verb("locate"), "spot": verb("spot"),
        "detect": verb("detect"), "identify": verb("identify"), "see": verb("see", "saw"),
        "recognize": verb("recognize"), "count": verb("count")}
SEARCH = {"look": verb("look"), "search": verb("search")}
ACT_ON = {"open": verb("open"), "close": verb("close"), "clean": ENTER["clean"],
          "wipe": verb("wipe"), "wash": verb("wash"), "check": ENTER["check"],
          "empty": verb("empty"), "fill": verb("fill"), "push": verb("push"),
          "pull": verb("pull"), "lift": verb("lift"), "point": verb("point"),
          "fold": verb("fold"), "throw": PLACE["throw"], "hold": GRASP["hold"]}
PEOPLE_VERBS = {"follow": verb("follow"), "guide": verb("guide"), "escort": verb("escort"),
                "lead": verb("lead", "led"), "accompany": verb("accompany"),
                "greet": verb("greet"), "meet": verb("meet", "met"), "call": verb("call"),
                "help": verb("help"), "wake": verb("wake", "woke"),
                "remind": verb("remind"), "find": FIND["find"], "ask": verb("ask"),
                "tell": verb("tell", "told"), "introduce": verb("introduce")}
INTRANSITIVE = {"stop": verb("stop"), "wait": verb("wait"), "come": MOTION["come"],
                "stay": verb("stay"), "continue": verb("continue"), "listen": verb("listen"),
                "hurry": MOTION["hurry"], "start": verb("start"), "follow": verb("follow")}
SAY = {"tell": PEOPLE_VERBS["tell"], "say": verb("say", "said"), "ask": PEOPLE_VERBS["ask"]}
WANT = {"want": verb("want"), "need": verb("need"), "like": verb("like")}
STATE_VERBS = {"like": WANT["like"], "want": WANT["want"], "need": WANT["need"],
               "prefer": verb("prefer"), "have": verb("have", "had"), "love": verb("love"),
               "drink": verb("drink", "drank"), "eat": verb("eat", "ate"),
               "own": verb("own"), "use": verb("use")}
ACTIVITY = {"do": verb("do", "did"), "carry": TRANSPORT["carry"], "hold": GRASP["hold"],
            "look": SEARCH["look"], "bring": DITRANSITIVE["bring"],
            "search": SEARCH["search"], "go": MOTION["go"], "wait": INTRANSITIVE["wait"]}
SPATIAL_PREPS = ("on", "in", "at", "under", "near", "behind", "beside", "inside", "by",
                 "above", "below", "beneath", "into", "onto")
ALL_VERBS: tuple[Verb, ...] = tuple(
    {id(v): v for group in (DITRANSITIVE, TRANSPORT, GRASP, PLACE, MOTION, ENTER, FIND,
                            SEARCH, ACT_ON, PEOPLE_VERBS, INTRANSITIVE, SAY, WANT,
                            STATE_VERBS)
     for v in group.values()}.values()
)
