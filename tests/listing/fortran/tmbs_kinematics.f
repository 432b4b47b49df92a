C ======================================================================
C PROGRAM TMBS_KINEMATICS (A. L. HELINSKI), rebuilt from the OCR text
C of the report's Appendix B (../shared/reference/tmbs-report.txt,
C lines 1593-2362). Its subroutines, Appendix D, are in subroutines.f.
C
C This is the test oracle of tmbs's menu (tests/listing/README.md): it
C is compiled with gfortran and fed the same scripted answers as
C `tmbs menu`. It is the listing, not a port: where the OCR can be read
C it is followed; where it is garbled, the reading is marked where it
C is made, as
C   C OCR <line>: <what the OCR shows> -> <the reading>, <why>
C with the OCR line numbers of tmbs-report.txt. The project's decisions
C on garbled passages (../shared/spec/original-program.md and the
C README's "Deliberate changes" of the menu) are followed and cited.
C
C Built (tests/listing/fortran/CMakeLists.txt) with
C   gfortran -std=legacy -fdec-math -fno-automatic -finit-local-zero
C     [-fdefault-real-8 -fdefault-double-8]
C -fdec-math: the listing calls VAX FORTRAN's DCOSD and DSIND.
C -fno-automatic -finit-local-zero: VAX FORTRAN allocated every
C   variable statically and the image started zeroed; the listing's
C   null answers rely on it (a variable never answered is zero).
C -fdefault-real-8 -fdefault-double-8: the double-precision build the
C   port follows (every REAL and every real literal in double);
C   without them the single-precision build, as the report ran it.
C
C Two changes of the machine, not of the program, are made throughout:
C - The listing writes to unit 5, the VAX terminal, which it also
C   reads. gfortran preconnects unit 5 to standard input only (a WRITE
C   to it is a runtime error), so every WRITE(5,...) is WRITE(6,...).
C - gfortran writes column 1 of a record as any other (no carriage
C   control), as tmbs prints it (README "The menu", Formats).
C ======================================================================
      PROGRAM TMBS_KINEMATICS
C
C OCR 1621-1657: the declarations are garbled; the arrays are read from
C their uses below (each subscripted name is declared with the
C dimensions of its subroutine's dummy argument). COM_Ux, COM_X, COM_Y
C (1627, 1630) and ANGVLb (1638) are declared there and never used:
C left out. "HXR" (1640) is WXRp, WXRb of option 3.
      REAL BASBAS(6,3),PLAPLA(6,3)
      REAL Pb(3),TRANS(3,3),R_TRANS(3,3)
      REAL ACTLEN(6),ACTVEC(6,3),TOACTp(6,3)
      REAL PLAb(6,3),BSWIVb(6,3)
      REAL ACT_LEG_COM(6)
      REAL FORCEb(3),TORQUp(3),FOACTp(6,3),FOACTb(6,3)
      REAL INERTp(3),ANGACp(6,3)
      REAL ACTUNI(6,3)
      REAL ANGVLp(6,3)
      REAL WXRp(6,3),WXRb(6,3)
      REAL PVLb(3),PVLxyz(6,3),ACTVEL(6)
C     ADDITIONAL VARIABLES USED IN THE CONTRAVES SECTION
      REAL Smat(6,6),Sinmat(6,6),Dmat(6,6)
      REAL LD(6),RATE(6)
C     ADDITIONAL VARIABLES USED FOR TRANSFORM ACTUATOR LENGTHS TO
C     SIX DEGREES OF FREEDOM
C OCR 1651: "REAL L(6), 5) Tmat 6, sz , Tinmat (6, se F1§6)" -> L(6),
C w(6), Tmat(6,6), Tinmat(6,6), Fi(6), the arrays TMATRIX and
C INVERSE_MATRIX are called with.
      REAL L(6),w(6),Tmat(6,6),Tinmat(6,6),Fi(6)
C OCR 1653: "REAL Mz (3. 3,3),My_pS1(3" -> the three generators and
C My_PSI (TMATRIX's dummy arguments Mx, My, Mz are 3x3).
      REAL Mx(3,3),My(3,3),Mz(3,3)
C OCR 1655: "REAL NEXTw{ g," -> NEXTw(6) and wEPS(6).
      REAL NEXTw(6),wEPS(6)
C OCR 1657: "DIMENSION x(e)" -> INDX(6), INVERSE_MATRIX's work array.
      DIMENSION INDX(6)
      CHARACTER*1 REPLY
C
C ********************* PARAMETERS ************************************
C OCR 1664: "INERTPp(1)" -> INERTp(1), as 1666 and 1668.
      INERTp(1) = 59000.        ! RING inertia in x
      INERTp(2) = 59000.        ! RING inertia in y
      INERTp(3) = 118000.       ! RING inertia in z
      RMASS=468.75              ! RING MASS
C OCR 1672: "ONEUTRAL=160.0033" -> DNEUTRAL, the name option 1 uses
C (1756).
      DNEUTRAL=160.0033         ! ACTUATOR LENGTH FOR NEUTRAL POSITION
C *********************************************************************
C
C     Call CONFIG to determine goemetry of platform and base.
C     Creates the vectors to describe the swivel points.
      CALL CONFIG(BASBAS,PLAPLA,HGT)
C
C OCR 1683-1714, FORMAT 1998: 35 slashes (1683); the text as the README
C decides (Deliberate changes 6): line breaks after "TMBS." and "lead",
C "model" without a period, "Once every part" where 1689 reads "ever",
C "degress" in (1) and (2), a blank line after the title and between
C the items, "(6) Stop Quit" where 1714 shows "! Stop Quit".
 2000 WRITE(6,1998)
 1998 FORMAT(///////////////////////////////////,
     +' This program is written strictly to play with',
     +' the kinematics of the TMBS.',/,' Once every part',
     +' of this program is correct it will eventually lead',/,
     +' into a ACSL simulation for a complete TMBS model',//,
     +' ********** PLAY MENU **********',/,
     +/,' (1) Given the six degress of freedom',/,
     +'     What are the actuator lengths ?',//,
     +' (2) Given the six degress of freedom and',
     +' the six actuator FORCES',/,
     +'     What are the net TORQUE and FORCE on the platform?',//,
     +' (3) Given the six degrees of freedom and the six',
     +' degrees in rates',/,'     What are the actuator velocities?',
     +//,' (4) CONTRAVES NOTES (S and D matrix)',//,
     +' (5) Given actuator lengths what are the six degrees?',//,
     +' (6) Stop Quit')
C
      WRITE(6,14)
   14 FORMAT(/,' ENTER 1,2,3,4,5 or 6 ')
      READ(5,*) IMENU
C OCR 1720-1726: ".58." -> .EQ.; "IF(IMENU .EQ. 6)5" -> STOP. The
C targets 408, 429, 819, 820 are as the IFs spell them; the labelled
C statements read ":08", "229", "219", "220" (1738, 1771, 1879, 2025).
      IF(IMENU .EQ. 1)GOTO 408
      IF(IMENU .EQ. 2)GOTO 429
      IF(IMENU .EQ. 3)GOTO 819
      IF(IMENU .EQ. 4)GOTO 820
      IF(IMENU .EQ. 6)STOP
      IF(IMENU .EQ. 5)GOTO 3000
      GOTO 2000
C
C *********************************************************************
C ****  Given the 6 degrees of orientation,                        ****
C ****  what is the length of each actuator.                       ****
C *********************************************************************
  408 CALL ASK_ORIENT(EUy,EUx,EUz,Y,X,Z)
      CALL ACTUATOR(Pb,BSWIVb,ACTVEC,EUx,EUy,EUz,
     +     Y,X,Z,HGT,BASBAS,PLAPLA)
C
C     CALCULATE DESIRED ACTUATOR LENGTHS
C     ACTLEN(IACT) = NORM [ ACTVEC(IACT) ]
      DO 338 IACT= 1,6
      CALL NORM(IACT,ACTVEC,ACTLEN,ACTUNI)
  338 CONTINUE
C
C     WRITE OUT LEG LEGNTH COMMANDS
C OCR 1755: "(/ /77, wawwss ACTUATOR LENGTHS ARk )" -> four slashes
C and ' ***** ACTUATOR LENGTHS *****' (README Deliberate changes 12).
C OCR 1756-1760: the loop's DO is lost; it is DO 341 (341 CONTINUE).
      WRITE(6,667)
  667 FORMAT(////,' ***** ACTUATOR LENGTHS *****')
      DO 341 IACT=1,6
      ACT_LEG_COM(IACT)=ACTLEN(IACT)-DNEUTRAL
      WRITE(6,1999) IACT,ACT_LEG_COM(IACT),ACTLEN(IACT)
C OCR 1758-1759: "(' ACTUATOR' LEG connAN L11,77= 7JFi2.4 + ax,
C ' LENGTH= ',F12.4" -> ' ACTUATOR LEG COMMAND L',I1,' = ',F12.4,4X,
C (README Deliberate changes 16: five blanks before LENGTH=).
 1999 FORMAT(' ACTUATOR LEG COMMAND L',I1,' = ',F12.4,
     +     4X,' LENGTH= ',F12.4)
  341 CONTINUE
      WRITE(6,892)
  892 FORMAT(/,' HIT RETURN TO CONTINUE')
C OCR 1763: "8670 280" -> READ(5,*) then GOTO 2000: the pause every
C other screen has, and the only way back to the menu.
      READ(5,*)
      GOTO 2000
C
C *********************************************************************
C ****  Given the actuator FORCES and the 6 degree orientation.    ****
C ****  what is the total force and torque on the platform.        ****
C *********************************************************************
  429 CALL ASK_ORIENT(EUy,EUx,EUz,Y,X,Z)
      WRITE(6,418)
C OCR 1773-1774: "(//- Enter the 6 actuator FORCEb e arated', + for
C actuator 1,2,3,4,5,6')" -> as the README reads it (Deliberate
C changes 9, low confidence).
  418 FORMAT(//,' Enter the 6 actuator FORCES separated',
     +     ' for actuator 1,2,3,4,5,6')
C OCR 1776: "6@AD(§ *)01 oz oi 04,Q5,Q6" -> READ(5,*)Q1,...,Q6.
      READ(5,*)Q1,Q2,Q3,Q4,Q5,Q6
C     ******** ACTUATOR FORCES Q1,Q2,Q3,Q4,Q5,Q6 ********
C
C     DETERMINE FORCE VECTOR BY KNOWING THE MAGNITUDE OF FORCE
C     AND NORMALIZING THE ACTUATOR VECTOR ACTVEC(IACT,ICOMP)
C     ACTVEC IS THE VECTOR DESCRIBING THE ACTUTOR LENGTH AND
C     ORIENTATION.
      CALL ACTUATOR(Pb,BSWIVb,ACTVEC,EUx,EUy,EUz,Y,X,
     +     Z,HGT,BASBAS,PLAPLA)
C OCR 1786: "DO 448 IACT=1" -> 1,6 (every loop over actuators).
      DO 448 IACT=1,6
      CALL NORM(IACT,ACTVEC,ACTLEN,ACTUNI)
  448 CONTINUE
C OCR 1789-1794: the unit vectors again, ACTVEC / ACTLEN (the same
C operations as NORM's, so the same values).
      DO 410 IACT=1,6
      DO 411 ICOMP=1,3
      ACTUNI(IACT,ICOMP)=
     +     ACTVEC(IACT,ICOMP)/ACTLEN(IACT)
  411 CONTINUE
  410 CONTINUE
C     CREATE FORCE VECTORS FOACTb(IACT,(X,Y,or Z))
C     FORCEb IN BASE CORDINATES
C OCR 1802: "Qa" -> Q4.
      DO 413 ICOMP=1,3
      FOACTb(1,ICOMP)=Q1*ACTUNI(1,ICOMP)
      FOACTb(2,ICOMP)=Q2*ACTUNI(2,ICOMP)
      FOACTb(3,ICOMP)=Q3*ACTUNI(3,ICOMP)
      FOACTb(4,ICOMP)=Q4*ACTUNI(4,ICOMP)
      FOACTb(5,ICOMP)=Q5*ACTUNI(5,ICOMP)
      FOACTb(6,ICOMP)=Q6*ACTUNI(6,ICOMP)
  413 CONTINUE
C     CONVERT FORCEb IN BASE CORDINATES TO PLATFORM CORDINATES
C OCR 1810: "REVER§E _TRANS(IACT, EUX ,EUx, EUz" -> REVERSE_TRANS(IACT,
C EUy,EUx,EUz, as every other call spells the angles.
      DO 431 IACT=1,6
      CALL REVERSE_TRANS(IACT,EUy,EUx,EUz,
     +     FOACTb,FOACTp)
  431 CONTINUE
C
C     ACCUMULATE THE FORCEb AND TORQUp IN PLATFORM CORDINATES
      DO 417 ICOMP=1,3
      FORCEb(ICOMP)=0.         ! INITIAL PREVIOUS ARRAYS TO ZERO
      TORQUp(ICOMP)=0.
  417 CONTINUE
C OCR 1824-1841: the loop's label is lost; it is DO 414 (414 in
C NETFORCE, which repeats this loop, 4360-4376).
      DO 414 IACT=1,6          ! FORCEb IN BASE CORD.
      FORCEb(1)=FORCEb(1)+FOACTb(IACT,1) ! FORCEb IN X
      FORCEb(2)=FORCEb(2)+FOACTb(IACT,2) ! FORCEb IN Y
      FORCEb(3)=FORCEb(3)+FOACTb(IACT,3) ! FORCEb IN Z
C     DETERMINE PLATFORM TORQUE FROM EACH ACTUATOR IN PLATFROM CORD.
      CALL CROSS(IACT,PLAPLA,FOACTp,TOACTp)
      WRITE(6,446)IACT,TOACTp(IACT,1),TOACTp(IACT,2),
     +     TOACTp(IACT,3)
C OCR 1833-1834: "(//,' TORQUE FROM ACT',I1,° EUx- ! + Fl12 Ely=',
C F12.4," "EUz= F12 4," -> as the README reads it (Deliberate
C changes 7): ' EUx= ', ' EUy=', ' EUz= ', each F12.4.
  446 FORMAT(//,' TORQUE FROM ACT',I1,' EUx= ',
     +     F12.4,' EUy=',F12.4,' EUz= ',F12.4)
      TORQUp(1)=TORQUp(1) + TOACTp(IACT,1) ! TORQUp IN X
      TORQUp(2)=TORQUp(2) + TOACTp(IACT,2) ! TORQUp IN Y
      TORQUp(3)=TORQUp(3) + TOACTp(IACT,3) ! TORQUp IN Z
  414 CONTINUE
C
C OCR 1847-1857: WRITE(5,444)TORQUp(1..3),FORCEb(1..3); FORMAT 444 as
C the README reads it (Deliberate changes 7, 8, 12: "INSTANTANIOUS",
C ' X= ',F15.6,' Y= ',F15.6,' Z= ',F15.6 twice, three slashes before
C the pause).
      WRITE(6,444)TORQUp(1),TORQUp(2),TORQUp(3),
     +     FORCEb(1),FORCEb(2),FORCEb(3)
  444 FORMAT(//,
     +' INSTANTANIOUS TORQUE ',/,' (PLATFORM CORDS)',/,
     +' X= ',F15.6,' Y= ',F15.6,' Z= ',F15.6,//,
     +' INSTANTANIOUS FORCE ',/,' (BASE CORDS)',/,
     +' X= ',F15.6,' Y= ',F15.6,' Z= ',F15.6,
     +///,' HIT RETURN TO CONTINUE')
      READ(5,*)
C
C     COMPUTE LOCAL PLATFORM ANGULAR ACCELERATION
C     ANGULAR ACCELERATION = SUM OF TORQUp / INERTIA
C OCR 1862-1866: "DO 521 ICOMP=" ... "221 CONTINUE" -> DO 521
C ICOMP=1,3; the WRITE's "ANGACP(1,1]" -> ANGACp(1,ICOMP) (the format
C prints ICOMP beside it); FORMAT 789 "(' AN ACp (V,11,7)7,4X, F12 8)"
C -> (' ANGACp(1,',I1,')',4X,F12.8).
      DO 521 ICOMP=1,3
      ANGACp(1,ICOMP) = TORQUp(ICOMP) / INERTp(ICOMP)
      WRITE(6,789)ICOMP,ANGACp(1,ICOMP)
  789 FORMAT(' ANGACp(1,',I1,')',4X,F12.8)
  521 CONTINUE
      GOTO 2000
C
C *********************************************************************
C ****  Given the 6 degree orientation and 6 degree rates,         ****
C ****  what are the actuator velocities?                          ****
C *********************************************************************
  819 CALL ASK_ORIENT(EUy,EUx,EUz,Y,X,Z)
      WRITE(6,510)
C OCR 1882-1885: "(// ... :nter ANGULAR Velocities /PLATFORM Cordinates
C ',, + éln RAb/s 'y/s' (x,y, and z  Separated'," -> as tmbs prints
C it: ' Enter ANGULAR Velocities /PLATFORM Cordinates ','(In RAD/s)',
C then ' (x,y, and z Separated by commas)'.
  510 FORMAT(//,' Enter ANGULAR Velocities /PLATFORM Cordinates ',
     +     '(In RAD/s)',/,' (x,y, and z Separated by commas)')
C OCR 1886: "AGVpr" -> AGVLpx (1889).
      READ(5,*)AGVLpx,AGVLpy,AGVLpz
C OCR 1892: "2029 CONTINUE" -> 3029, the DO's label (1887).
      DO 3029 IACT=1,6
      ANGVLp(IACT,1)=AGVLpx
      ANGVLp(IACT,2)=AGVLpy
      ANGVLp(IACT,3)=AGVLpz
 3029 CONTINUE
C
      WRITE(6,516)
C OCR 1896-1899: as the README reads it (Deliberate changes 9: no
C "(In/s)").
  516 FORMAT(' Enter LINEAR Velocities/BASE CORDS',/,
     +     ' (x,y, and z Separated by commas)')
      READ(5,*)XVLb,YVLb,ZVLb
C OCR 1902-1904: "PVLDL(2 YVLb", "PVLb(1 XVLb", "PVLbL(3 ZVLb".
      PVLb(2)=YVLb
      PVLb(1)=XVLb
      PVLb(3)=ZVLb
C
C OCR 1908-1919: DO 367 IACT=1,6; CROSS(IACT,ANGVLp,PLAPLA,WXRp);
C "FORWA TRANS(IAC% EVy, EU + EUz WXRp,WXRb)" -> FORWARDTRANS(IACT,
C EUy,EUx,EUz,WXRp,WXRb); "PVLxgz" -> PVLxyz.
      DO 367 IACT=1,6
      CALL CROSS(IACT,ANGVLp,PLAPLA,WXRp) ! wx r in plat cords.
      CALL FORWARDTRANS(IACT,EUy,EUx,
     +     EUz,WXRp,WXRb)      ! wx r in base cords.
      DO 368 ICOMP=1,3
      PVLxyz(IACT,ICOMP)= PVLb(ICOMP)+WXRb(IACT,ICOMP)
  368 CONTINUE
  367 CONTINUE
C
C     FIND UL UNIT ACTUATOR VECTOR
C OCR 1924-1925: "ACTUATOR(Pb,BSWIVb,ACTVEC,EUx, EUy,EUz Pb,Y,X, N + 1,
C HGT" -> the call of every other option (the stray "Pb" is noise, the
C "1" is Z).
      CALL ACTUATOR(Pb,BSWIVb,ACTVEC,EUx,EUy,EUz,Y,X,
     +     Z,HGT,BASBAS,PLAPLA)
C     FIND UNIT VECTOR OF ACTUATOR
C OCR 1928-1932: "DO 499 IACT=1" ... "299 CONTIN" -> DO 499 IACT=1,6.
      DO 499 IACT=1,6
      CALL NORM(IACT,ACTVEC,ACTLEN,ACTUNI)
  499 CONTINUE
C
      WRITE(6,5789)
 5789 FORMAT(////,' ACTUATOR VECTOR:',///)
C OCR 1937-1971: "CO 401 IACT=1,6"; FORMAT 402 as the README reads it
C (Deliberate changes 16: four blanks before ACTUATOR UNIT, two before
C X=). The label 401 also ends the loop that zeroes ACTVEL below
C (1980-1982); FORTRAN allows no label twice, so this loop ends at 4011.
      DO 4011 IACT=1,6
      WRITE(6,402)IACT,ACTLEN(IACT),ACTUNI(IACT,1),
     +     ACTUNI(IACT,2),ACTUNI(IACT,3)
  402 FORMAT(' ACT ',I1,3X,'MAGNITUDE= ',
     +     F9.3,3X,' ACTUATOR UNIT ',' X= ',F6.3,1X,
     +     'Y= ',F6.3,1X,'Z= ',F6.3)
 4011 CONTINUE
C
      WRITE(6,404)
  404 FORMAT(//,' Hit Return To Continue')
      READ(5,*)
C
C     TAKE DOT PRODUCT OF ACTUNI AND PVLxyz TO
C     FIND THE ACTUATOR VELOCITY
      DO 401 IACT=1,6
      ACTVEL(IACT)=0.
  401 CONTINUE
C OCR 1983-1988: "DO 4445 1ACT=1,6", "00 4436 I1COMP=1,3" -> DO 4446
C ICOMP=1,3 (the labels 4446 and 4445 stand at 1952-1953).
      DO 4445 IACT=1,6
      DO 4446 ICOMP=1,3
      ACTVEL(IACT) =
     +     ACTVEL(IACT) + ACTUNI(IACT,ICOMP)*PVLxyz(IACT,ICOMP)
 4446 CONTINUE
 4445 CONTINUE
C
C OCR 1990-1993: FORMAT 9624 as the README reads it (Deliberate changes
C 12, 15): seven slashes, ' LINEAR POINT VELOCITIES',' ON PLATFORM',
C 18X before the swivel title, 15X before 'ACTUATOR VELOCITY'.
      WRITE(6,9624)
 9624 FORMAT(///////,' LINEAR POINT VELOCITIES',
     +     ' ON PLATFORM',//,18X,' SWIVEL POINT VELOCITY (XYZ) ',
     +     15X,'ACTUATOR VELOCITY',//)
      DO 396 IACT=1,6
      WRITE(6,9625)IACT,PVLxyz(IACT,1),PVLxyz(IACT,2),
     +     PVLxyz(IACT,3),ACTVEL(IACT)
 9625 FORMAT(1X,'ACTUATOR(',I1,')',F12.4,3X,F12.4,
     +     3X,F12.4,8X,F12.4)
  396 CONTINUE
C
      WRITE(6,4507)
 4507 FORMAT(' HIT RETURN TO CONTINUE')
      READ(5,*)
C OCR 2006: "GOTO 200" -> GOTO 2000, the menu.
      GOTO 2000
C
C *********************************************************************
C *****************  FROM CONTRAVES NOTES  ****************************
C ****  BASED ON PROPOSAL FOR A TANK MOTION BASE SIMULATOR P-25615 ***
C ****  25615  VOLUME 2 - APP                                      ****
C *********************************************************************
C     PART 1 FROM PAGE A-17
C     SOLVE FOR THE A AND B MATRIX
C
C     ASK FOR THE SIX DEGREES OF FREEDOM
C OCR 2025, 2028: "Y,X,2" -> Y,X,Z; "HET" -> HGT.
  820 CALL ASK_ORIENT(EUy,EUx,EUz,Y,X,Z)
C     Find S matrix and S INVERSE matrix
      CALL SMATRIX(EUy,EUx,EUz,Y,X,Z,
     +     BASBAS,PLAPLA,HGT,Smat,Sinmat)
C
C     Determine D matrix
      CALL DMATRIX(Sinmat,INERTp,RMASS,Dmat)
C
C OCR 2038-2045: FORMAT 633 as tmbs prints it: three slashes, the
C title, four slashes, (1) and its note on two lines, a blank line,
C (2) likewise, two blank lines, (3) (README Deliberate changes 12).
  677 WRITE(6,633)
  633 FORMAT(///,' ** CONTRAVES MENU ** ',////,
     +' (1) Given the 6 actuator rates, ',
     +'what are the degree rates?',/,
     +'     (Based from S inverse matrix)',//,
     +' (2) Given the 6 degree rates, ',
     +'what are the 6 actuator rates?',/,
     +'     (Based from the S matrix)',///,
     +' (3) Return to main menu')
      READ(5,*)ICHOICE
C
      IF(ICHOICE .EQ. 3) GOTO 2000
      IF(ICHOICE .EQ. 1)THEN
      WRITE(6,634)
  634 FORMAT(///,' Enter the 6 actuator rates - ',
     +     ' LD1,LD2,LD3,LD4,LD5,LD6 separated by commas')
      READ(5,*)LD(1),LD(2),LD(3),LD(4),LD(5),LD(6)
      CALL RATES(ICHOICE,LD,Smat,Sinmat,RATE)
      DO 4276 IACT=1,6
      ANGVLp(IACT,1)=RATE(1)
      ANGVLp(IACT,2)=RATE(2)
      ANGVLp(IACT,3)=RATE(3)
 4276 CONTINUE
C OCR 2067-2069: "RATE(L), RATE(ZA RATE(RA%RATE(4), E(6" ->
C RATE(1),...,RATE(6); FORMAT 40 (2070-2085): "' X *'" -> ' X '.
      WRITE(6,40)RATE(1),RATE(2),RATE(3),RATE(4),
     +     RATE(5),RATE(6)
   40 FORMAT(///////,'  RATES: ',//,
     +' ANGULAR RATES:',//,
     +' X ',F9.3,' RAD/SEC',/,
     +' Y ',F9.3,' RAD/SEC',/,
     +' Z ',F9.3,' RAD/SEC',///,
     +' Trans RATES:',//,
     +' X ',F9.3,' IN/SEC',/,
     +' Y ',F9.3,' IN/SEC',/,
     +' Z ',F9.3,' IN/SEC',//,
     +' Hit Return to Continue')
      READ(5,*)
      GOTO 677
      ENDIF
C
      IF(ICHOICE .EQ. 2)THEN
      WRITE(6,635)
C OCR 2093-2094: "(PLATFORH CORDS) ', + Y, 2 setarated bK" -> as the
C README reads it: ' X, Y, Z separated by commas' on the same line.
  635 FORMAT(///,' Enter the 3 angular rates (PLATFORM CORDS) ',
     +     'X, Y, Z separated by commas')
C OCR 2095-2097: "p(1:1),ANGVLR(1, 25 ANGVLp(l 3)" -> ANGVLp(1,1),
C ANGVLp(1,2),ANGVLp(1,3).
      READ(5,*)ANGVLp(1,1),ANGVLp(1,2),ANGVLp(1,3)
      WRITE(6,636)
  636 FORMAT(///,' Enter the 3 Translational rates, ',
     +     'Base cords',/,
     +     ' X,Y,Z separated by commas',/)
C OCR 2102: "XVLb, WVLb, ZVLb" -> XVLb,YVLb,ZVLb (RATE(5)=YVLb, 2110).
      READ(5,*)XVLb,YVLb,ZVLb
C OCR 2106-2111: "RATE(4)=X" -> RATE(4)=XVLb (as 5 and 6).
      RATE(1)=ANGVLp(1,1)
      RATE(2)=ANGVLp(1,2)
      RATE(3)=ANGVLp(1,3)
      RATE(4)=XVLb
      RATE(5)=YVLb
      RATE(6)=ZVLb
      CALL RATES(ICHOICE,LD,Smat,Sinmat,RATE)
      GOTO 677
      ENDIF
C OCR 2114-2136: no statement follows the two IF blocks but comments:
C any other ICHOICE runs on into label 3000, option 5 (README
C Deliberate changes 3).
C
C *********************************************************************
C     Given the Actuator Lengths, what are the 6 degrees orientation?
C     This section is based on notes from Contraves on the inverse
C     TRANSFORMATION this involves the Newton Raphson method.
C
C     W= (EUx,EUy,EUz,X,Y,Z+hgt)
C
C     Take initial guess on W
C *********************************************************************
C     Initial Matrices based on the generation of infinitesimal
C     rotations about x, y, and z.
C OCR 2136-2174: "3000 Mx(1,1 0." then 26 assignments the OCR turned
C into columns of noise. They are the generators of Eq 62-64 (the spec,
C section 3, option 5): Mx(2,3) = -1, Mx(3,2) = 1, My(1,3) = 1,
C My(3,1) = -1, Mz(1,2) = -1, Mz(2,1) = 1, every other element 0.,
C in the order (1,1), (1,2), ... (3,3) of each matrix.
 3000 Mx(1,1)=0.
      Mx(1,2)=0.
      Mx(1,3)=0.
      Mx(2,1)=0.
      Mx(2,2)=0.
      Mx(2,3)=-1.
      Mx(3,1)=0.
      Mx(3,2)=1.
      Mx(3,3)=0.
      My(1,1)=0.
      My(1,2)=0.
      My(1,3)=1.
      My(2,1)=0.
      My(2,2)=0.
      My(2,3)=0.
      My(3,1)=-1.
      My(3,2)=0.
      My(3,3)=0.
      Mz(1,1)=0.
      Mz(1,2)=-1.
      Mz(1,3)=0.
      Mz(2,1)=1.
      Mz(2,2)=0.
      Mz(2,3)=0.
      Mz(3,1)=0.
      Mz(3,2)=0.
      Mz(3,3)=0.
C
      WRITE(6,3001)
 3001 FORMAT(' Enter the actuator lengths separated by commas',
     +     ' (In Inches)',/,
     +     ' ie 160.,160.,160.,160.,160.,160.')
C OCR 2184: "READ(S, ¥JL{TTL(3) 03} rea) tots) otes" -> the six lengths.
      READ(5,*)L(1),L(2),L(3),L(4),L(5),L(6)
C
 3067 WRITE(6,3011)
C OCR 2188-2192: FORMAT 3011 with "b¥: Wi/," -> 'by:',//.
 3011 FORMAT(' Iterations are governed by:',//,
     +     ' 1) Number of Iterations',//,
     +     ' 2) An Epsilon cost error limit',///,
     +     ' Enter 1 or 2')
      READ(5,*)IGOV
      IF(IGOV .NE. 1 .AND. IGOV .NE. 2)THEN
      GOTO 3067
      ENDIF
C
      IF(IGOV .EQ. 1)THEN
      WRITE(6,3012)
 3012 FORMAT(' Enter limit on iterations')
      READ(5,*)ITERLM
      ELSE
      WRITE(6,3013)
C OCR 2208-2212: FORMAT 3013 and its READ, garbled -> the prompt tmbs
C prints (README Deliberate changes 10, 12) and the six epsilons.
 3013 FORMAT(' Enter Epsilon for each degree of freedom',
     +     ' separated by commas',/,' (EUx,EUy,EUz,X,Y,Z)')
      READ(5,*)wEPS(1),wEPS(2),wEPS(3),wEPS(4),wEPS(5),wEPS(6)
      ENDIF
C
C *** Take a wild initial guess on the six degrees ***
C     (In ACSL this will be based on previous value)
C     comp=1,6 (roll,pitch,yaw,fa,ss,vert)
C
C     FIND AVERAGE ACTUATOR LENGTH
      SUM=0
      DO 3005 IACT=1,6
      SUM=SUM+L(IACT)
 3005 CONTINUE
C
      AVERAGE= SUM/6.
C OCR 2234-2235: the ATAN expressions beside w(1) and w(2) stand after
C a "!": they are comments, and w(1) = w(2) = 0 (the spec, section 3,
C option 5, Reading).
      w(1)=0.       ! ATAN(...) ROLL initial guess in Rads
      w(2)=0.       ! ATAN(.../175.) PITCH initial guess in Rads
      w(3)=0.       ! YAW initial guess in Rads
      w(4)=0.       ! FA initial guess in In
      w(5)=0.       ! SS initial guess in In
      w(6)=AVERAGE  ! VERT initial guess in In
C
      ITERATION=1
C
C OCR 2244: "TMATRIX(1,w, PLAP%A%BASBAS s HGT,Mx, My, Mz + s Tma" ->
C TMATRIX(L,w,PLAPLA,BASBAS,HGT,Mx,My,Mz,Tmat,Fi), its dummy
C arguments (3971-3972).
 5000 CALL TMATRIX(L,w,PLAPLA,BASBAS,HGT,Mx,My,Mz,
     +     Tmat,Fi)
C
C     Find Tinmat
      N=6
      CALL INVERSE_MATRIX(Tmat,Tinmat,INDX,N)
C     Determine new guess on w(i)
C     By Newton Raphson method
C          6        (n+1)  (n)
C     fi + SUM [df(i)/dw(k)] * (w(k) - w(k)) = 0
C         k=1
C     or by Contraves notes; w(n+1) = w(n) - Tinmat * fi
C                              6x1     6x1   6x6     6x1
      DO 3070 IROW=1,6
      NEXTw(IROW)= 0.
      DO 3080 ICOL=1,6
      NEXTw(IROW)= NEXTw(IROW) -
     +     Tinmat(IROW,ICOL)*Fi(ICOL)
 3080 CONTINUE
      NEXTw(IROW)=NEXTw(IROW)+w(IROW)
 3070 CONTINUE
C
C OCR 2281-2302: the two governing rules, garbled. Read as the README
C decides (Deliberate changes 1 and 11): mode 1 goes on while ITERATION
C .LE. ITERLM (2282), so a limit of N makes N+1 updates; mode 2 prints
C one line for each element whose change is not below its epsilon
C (2287, .GE.), with that element's index in the I1 (2291), and goes on
C while any element exceeded (2301-2302). The labels 3016 and 3019 are
C those of 2270-2271.
      IF(IGOV .EQ. 1)THEN
      IF(ITERATION .LE. ITERLM)THEN
      GOTO 3053
      ENDIF
      ELSE
      IEXCEED=0
      DO 3016 I=1,6
      IF(ABS(NEXTw(I)-w(I)) .GE. wEPS(I) )THEN
      WRITE(6,3019)I
 3019 FORMAT(' Iteration ',I1,' element of w exceeded')
      IEXCEED=1
      ENDIF
 3016 CONTINUE
      IF(IEXCEED .EQ. 1)THEN
      GOTO 3053
      ENDIF
      ENDIF
C
C     Write Results
C OCR 2306-2345: the result's statements are lost but for their labels
C (5056, 3049, 3040, 3043, 3041, 3045, 3047) and fragments. Read as the
C README decides (Deliberate changes 2, 12): w takes the last update
C (DO 5056), then ITERATION (I5) and a blank line, the six lengths
C (' L=  ', F11.4), the column titles, w with VERT - HGT (' w=  ',
C F11.6), a blank line, Fi (' Fi= ', E11.4) as TMATRIX left it (at the
C iterate the last update started from), the pause.
      DO 5056 I=1,6
      w(I)=NEXTw(I)
 5056 CONTINUE
C
      WRITE(6,3049)ITERATION
 3049 FORMAT(' ITERATION = ',I5,/)
      WRITE(6,3040)L(1),L(2),L(3),L(4),L(5),L(6)
 3040 FORMAT(' L=  ',6(1X,F11.4),/)
      WRITE(6,3043)
 3043 FORMAT(14X,'EUx',9X,'EUy',9X,'EUz',10X,'fa',10X,'ss',4X,
     +     'vert-hgt')
      WRITE(6,3041)w(1),w(2),w(3),w(4),w(5),w(6)-HGT
 3041 FORMAT(' w=  ',6(1X,F11.6))
      WRITE(6,3045)Fi(1),Fi(2),Fi(3),Fi(4),Fi(5),Fi(6)
 3045 FORMAT(/,' Fi= ',6(1X,E11.4))
      WRITE(6,3047)
 3047 FORMAT(' HIT RETURN TO CONTINUE')
      READ(5,*)
      GOTO 2000
C
C OCR 2349-2359: "ITERATION=ITERATION+1", a DO over w, "GOTO 5000", a
C FORMAT "(' w=',6 ..." whose width is lost. Read as the README decides
C (Deliberate changes 11): the new w printed as 6(1X,F10.6), VERT (not
C VERT - HGT). The labels 3053 and 3057 are those of 2322-2325.
 3053 ITERATION=ITERATION+1
      DO 3057 I=1,6
      w(I)=NEXTw(I)
 3057 CONTINUE
      WRITE(6,3058)w(1),w(2),w(3),w(4),w(5),w(6)
 3058 FORMAT(' w=',6(1X,F10.6))
      GOTO 5000
C
      END
