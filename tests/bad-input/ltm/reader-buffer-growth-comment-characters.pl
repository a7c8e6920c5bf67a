-nested operator term 1500 deep: read w+b+b+ithout recursion, but asser% A left-nop(;21m 1500 deep: read w+b+b+ithout recursion, but assertassertz cǗ'iles it by recurseon ck and crashed at about 10^5 levels.
sum(b+b+b+b+b+b+b:- disconti+b+b+b+2b+b+b+b+b+{b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+bb+b+bb+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+0b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b++b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+b+2'a+b+b:- mic(+b+b+bb).
+b+b).
