C ======================================================================
C The subroutines of PROGRAM TMBS_KINEMATICS, rebuilt from the OCR
C text of the report's Appendix D, "LISTING OF FORTRAN SUBROUTINES
C COMMON TO APPENDIX B & C" (../shared/reference/tmbs-report.txt, lines
C 2707-4411): those the menu program calls. (ACCEL, EULERRATE,
C EULERPARAM, NETFORCE and S_MATRIX serve the ACSL program only.)
C Conventions as in tmbs_kinematics.f: WRITE(5,...) is WRITE(6,...),
C and each reading of a garbled passage is marked
C   C OCR <line>: <what the OCR shows> -> <the reading>, <why>
C ======================================================================
C
      SUBROUTINE CONFIG(BASBAS,PLAPLA,HGT)
C     This subroutine contains the geometry configuration of the
C     platform and base of the TMBS. Thus the platform cordinate
C     system and base cordinate system are derived here by means of
C     determining the vectors from the origin (center) to the swivel
C     points.
C     INPUT: NONE
C     OUTPUT: BASBAS(IACT,ICOMP) IACT=1,6 ICOMP= 1,2 or 3
C             (Base vectors in base cordinates) X,Y or Z
C             PLAPLA(IACT,ICOMP)
C             (Platform vectors in platform cordinates)
C             HGT (Neutral position distance between the base and
C             platform cordinate systems.)
      REAL BASBAS(6,3),PLAPLA(6,3)
C OCR 2733: "REAL*8.PI,ANGLE,BELB" -> REAL*8 PI,ANGLE,DELB. DELB is
C REAL*8 but DELP (2870) is not declared: in the single-precision build
C DELB holds the single-precision literal 4.1288687 widened, DELP is
C single.
      REAL*8 PI,ANGLE,DELB
      HGT= 153.73 - 28.  ! INITIAL DISTANCE BETWEEN BASE & PLATFORM
C     BASE GROUND PLATFORM UNIVERSAL CORDINATES:
C     VECTOR CONFIGURATION FOR CURRENT DESIGN
C
C     RB= RADIUS OF BASE = 125.0 IN
C     "O" REPRESENTS ACTUATOR SWIVEL POINT
      WRITE(6,669)
C OCR 2742-2783: FORMAT 669, the top view of the base, keeps only
C fragments: "ACT4 0 TOP VIEW OF BASE" (2748), "(GUN)} O ACTS" (2761),
C "120 Xemoommen" (2763), "7_1'2'0 0 ACT1" (2765), slashes (2767-2777),
C "ACT3 O" (2779), "0 ACT2" (2781), then the pause (2783). The drawing
C below places those fragments where the joints are (Table 1: ACT1 and
C ACT6 at 0 deg -+ 4 deg, the others in pairs at +-120 deg). It is not
C compared with tmbs's, which draws the views from the geometry (the
C test's table of deliberate differences, "top views").
  669 FORMAT(' ',/,
     +' ',/,
     +'      ACT4 O              TOP VIEW OF BASE',/,
     +'             O ACT5',/,
     +'              \',/,
     +'               \',/,
     +'                \',/,
     +'                 |',/,
     +'                 |  (GUN)           O ACT6',/,
     +'            120  X-----------------------> 0 DEG',/,
     +'           -120  |                  O ACT1',/,
     +'                 |',/,
     +'                /',/,
     +'               /',/,
     +'              /',/,
     +'      ACT3 O',/,
     +'             O ACT2',/,
     +' ',/,
     +/,' Hit Return To Continue ')
      READ(5,*)
C     BASBAS( ACTUATOR # ,( 1 2 or 3) )
C                         X Y or Z
C OCR 2789: "c PI=3.141592654" -> a comment (PI is never used: DCOSD
C and DSIND take degrees).
C     PI=3.141592654
      IACT=1               ! INDEX ACTUATOR
      ANGLE= 0.            ! INITIAL ANGLE
      RB=125.0             ! BASE RADIUS
C OCR 2793, 2797, 2803: a "c" in column 1 of "c DELB = 4.1288687",
C "c BASBAS(IACT,3)= 0." and "c ANGLE=ANGLE-120." would make comments
C of them; they are statements (without DELB and the step of ANGLE the
C joints would not be Table 1's). The "c" marks, as at 2871 and 2879,
C are the listing's loop brackets. DELB is the literal (the spec,
C section 1): SIN-1(9/125) is 4.12886872 deg.
      DELB = 4.1288687     ! DELTA SMALL ANGLE:SIN-1( 9/125)
C OCR 2794-2804: "OSDEANGLE -DELB" -> DCOSD(ANGLE-DELB); the missing
C closing parentheses are restored.
      DO 10 I=1,3
      BASBAS(IACT,1)= RB * DCOSD(ANGLE-DELB)   ! X component
      BASBAS(IACT,2)= RB * DSIND(ANGLE-DELB)   ! Y component
      BASBAS(IACT,3)= 0.                        ! Z component
      BASBAS(IACT+1,1) = RB * DCOSD(ANGLE-120.+DELB) ! X component
      BASBAS(IACT+1,2) = RB * DSIND(ANGLE-120.+DELB) ! Y component
      BASBAS(IACT+1,3) = 0.                     ! Z component
      IACT=IACT+2
      ANGLE=ANGLE-120.
   10 CONTINUE
C
C OCR 2808-2817: FORMAT 3000 garbled; read as the README decides
C (Deliberate changes 12, 15): seven slashes, the title, RADIUS (F6.2),
C 34X before 'VECTOR COMPONENTS', the header with 8X between columns.
      WRITE(6,3000)RB
 3000 FORMAT(///////,
     +' ********** BASE UNIVERSAL VECTORS **********',
     +//,' RADIUS = ',F6.2,' IN',
     +//,34X,'VECTOR COMPONENTS',/,' ACTUATOR',8X,
     +'-------X-------',8X,'-------Y-------',
     +8X,'----Z-----')
      DO 3002 IACT=1,6
      WRITE(6,3010)IACT,BASBAS(IACT,1),BASBAS(IACT,2),
     +     BASBAS(IACT,3)
C OCR 2821: "(GX 11, 10X F15.5" -> (6X,I1,10X,F15.5.
 3010 FORMAT(6X,I1,10X,F15.5,8X,F15.5,8X,F10.3)
 3002 CONTINUE
      WRITE(6,3004)
 3004 FORMAT(' HIT RETURN TO CONTINUE')
      READ(5,*)
C
C     PLATFORM UNIVERSAL CORDINATES
C     VECTOR CONFIGURATION FOR CURRENT DESIGN
C
C     RP = RADIUS OF PLATFORM = 100 IN
C     "O" REPRESENTS ACTUATOR SWIVEL POINT
      WRITE(6,667)
C OCR 2843-2864: FORMAT 667, the top view of the platform, keeps
C "O represents swivel point" (2844), "ACT5" (2845), "O TOP VIEW OF
C PLATFORM" (2846), "// ACT6" (2850), "ACT4" (2852), "X....... 0 DEG"
C (2854), "120, 60 (GUN)" (2855), "ACT3" (2857), "ACT1" (2858), "ACT2"
C (2862), the pause with a slash after it (2864). Drawn as for 669; not
C compared.
  667 FORMAT(' ',/,
     +' O represents swivel point',/,
     +'                       ACT5',/,
     +'                         O   TOP VIEW OF PLATFORM',/,
     +'                        /  O',/,
     +'                       /  /  ACT6',/,
     +'      ACT4            /  /',/,
     +'         O           /  /',/,
     +'         |          /  /',/,
     +'         |         X..................... 0 DEG',/,
     +'         O      120  60  (GUN)',/,
     +'      ACT3          .  .',/,
     +'                     .  .  ACT1',/,
     +'                      .  .',/,
     +'                       .  O',/,
     +'                         O',/,
     +'                       ACT2',/,
     +' ',/,
     +/,' Hit Return To Continue ',/)
      READ(5,*)
C     PLAPLA( ACTUATOR # , (1 2 or 3) )
C OCR 2867: "JACT= 1" -> IACT=1 (the index of 2872-2878).
      IACT= 1
      RP= 100.             ! RADIUS OF PLATFORM
      ANGLE=-60.           ! INITIAL ANGLE
      DELP= 5.1636072      ! DELTA SMALL ANGLE BETWEEN ACTS:SIN -1 (9/100)
C OCR 2871, 2879, 2880: "c DO 200 I=1,3", "c ANGLE = ANGLE - 120.",
C "(2:00 CONTINUE" -> statements (see 2793 above), 200 CONTINUE.
      DO 200 I=1,3
      PLAPLA(IACT,1) = RP * DCOSD(ANGLE+DELP)   ! X component
      PLAPLA(IACT,2) = RP * DSIND(ANGLE+DELP)   ! Y component
      PLAPLA(IACT,3) = 0.                       ! Z component
      PLAPLA(IACT+1,1) = RP * DCOSD(ANGLE-DELP) ! X component
      PLAPLA(IACT+1,2) = RP * DSIND(ANGLE-DELP) ! Y component
      PLAPLA(IACT+1,3) = 0.                     ! Z component
      IACT = IACT + 2                           ! INDEX ACTUATOR
      ANGLE = ANGLE - 120.
  200 CONTINUE
C OCR 2882-2887: FORMAT 3011 as the README decides (Deliberate changes
C 15): a row of 29 asterisks, the title, RADIUS, 35X, 10X between the
C header's columns.
      WRITE(6,3011)RP
 3011 FORMAT(///////,'*****************************',
     +/,' ********** PLATFORM UNIVERSAL VECTORS **********',
     +//,' RADIUS = ',F6.2,' IN',
     +//,35X,'VECTOR COMPONENTS',/,' ACTUATOR',10X,
     +'-------X-------',10X,'-------Y-------',
     +10X,'------Z-----')
      DO 3022 IACT=1,6
      WRITE(6,3014)IACT,PLAPLA(IACT,1),PLAPLA(IACT,2),
     +     PLAPLA(IACT,3)
 3014 FORMAT(6X,I1,12X,F15.5,8X,F15.5,8X,F12.5)
C OCR 2892: "2022 CONTINUE" -> 3022, the DO's label.
 3022 CONTINUE
      WRITE(6,663)
  663 FORMAT(' HIT RETURN TO CONTINUE')
      READ(5,*)
      RETURN
      END
C
C **********************************************************************
      SUBROUTINE ASK_ORIENT(EUy,EUx,EUz,Y,X,Z)
C     This subroutine asks for the currnt orientation of the platform
C     in terms of the six degrees of freedom.
C     INPUT: NONE
C     OUTPUT: EUy,EUx,EUZ,Y,X,Z
      REAL EUx,EUy,EUz
C OCR 2920-2927: FORMAT 3025 and 3027 and their READs, garbled; read as
C the README decides (Deliberate changes 8, 12): eight slashes each,
C "repectively", "VERT (In inches)".
  408 WRITE(6,3025)
 3025 FORMAT(////////,' Enter command EUx, EUy, EUz (In rads)?',
     +     /,' X, Y, Z rotations repectively')
      READ(5,*)EUx,EUy,EUz
      WRITE(6,3027)
 3027 FORMAT(////////,' Enter F/A, S/S, VERT (In inches)?',
     +     /,' X, Y, Z respectively')
      READ(5,*)X,Y,Z
      RETURN
      END
C
C **********************************************************************
      SUBROUTINE NORM(IACT,VECTOR,MAG,UNIT_VECTOR)
C     This subroutine normalizes a vector into a unit vector by
C     dividing each component by its magnitude (norm)
C     INPUT; IACT,VECTOR
C     OUTPUT: MAG, UNIT_VECTOR
      REAL VECTOR(6,3),MAG(6),UNIT_VECTOR(6,3)
C     FIND NORM
      MAG(IACT) = SQRT(
     +     VECTOR(IACT,1)**2
     +   + VECTOR(IACT,2)**2
     +   + VECTOR(IACT,3)**2 )
C     DETERMINE THE UNIT VECTOR
      UNIT_VECTOR(IACT,1) =
     +     VECTOR(IACT,1)/MAG(IACT)
      UNIT_VECTOR(IACT,2) =
     +     VECTOR(IACT,2)/MAG(IACT)
      UNIT_VECTOR(IACT,3) =
     +     VECTOR(IACT,3)/MAG(IACT)
      RETURN
      END
C
C **********************************************************************
C OCR 2969-2970: "ACTUATOR(Pb,BSHWIVDb, EUx, EUy,EUz Pb, Y,X,Z,HGT,
C BASBAS, PLAPLA)" -> (Pb,BSWIVb,ACTVEC,EUx,EUy,EUz,Y,X,Z,HGT,BASBAS,
C PLAPLA), as every call passes them (1740, 1784) and 2979 lists
C ACTVEC among the outputs.
      SUBROUTINE ACTUATOR(Pb,BSWIVb,ACTVEC,EUx,EUy,EUz,
     +     Y,X,Z,HGT,BASBAS,PLAPLA)
C     This subroutine calculates the actuator vector describing the
C     actuator length and orientation in space by Base Cordinates.
C     INPUT: EUx,EUy,EUz (In rads)
C            Y, X, Z     (In inches)
C            BASBAS PLAPLA
C     OUTPUT: Pb,BSWIVb,ACTVEC
      REAL PLAb(6,3),PLAPLA(6,3),Pb(3)
      REAL BASBAS(6,3),ACTVEC(6,3),BSWIVb(6,3)
      REAL EUx,EUy,EUz
      REAL Y,X,Z,HGT
C     P VECTOR IS REFERENCE FROM ORIGIN OF BASE CORDINATES TO
C     ORIGIN OF PLATFORM CORDINATES
      Pb(2)= Y          ! Y component
      Pb(1)= X          ! X component
      Pb(3)= HGT+Z      ! Z component
C     DETERMINE VECTOR FROM SWIVEL PLATFORM TO BASE
      WRITE(6,12)
   12 FORMAT(//////,'  SWIVEL POINT VECTORS ',
     +     ' (Base cordinate origin to platfrom swivel)',///)
      DO 512 IACT=1,6
C OCR 3003: "FORHARDTRANS" -> FORWARDTRANS (3080 is its SUBROUTINE).
      CALL FORWARDTRANS(IACT,EUy,EUx,EUz,
     +     PLAPLA,PLAb)
      DO 511 ICOMP=1,3
      BSWIVb(IACT,ICOMP) = PLAb(IACT,ICOMP)
     +     + Pb(ICOMP)
  511 CONTINUE
      WRITE(6,13)IACT,BSWIVb(IACT,1),BSWIVb(IACT,2),
     +     BSWIVb(IACT,3)
C OCR 3013: FORMAT 13 is unreadable ("(! Acruno'; (olga) A KT8, 00,
C 0y"); read as 669 below, the other table's rows (README Deliberate
C changes 14).
   13 FORMAT(' ACTUATOR(',I1,') = ',F12.4,3X,F12.4,3X,F12.4)
  512 CONTINUE
C     WRITE(5,16)
C  16 FORMAT(//,' Hit Return to Continue')
C     READ(5,*)
C
C     CALCULATE THE ACTUATOR VECTOR IN BASE CORDINATES
C     ACTVEC( ACTUATOR , X Y or Z )
C            ( 1-6     ,  1,2,3  )
C            = BSWIVb - BASBAS
C              3x1      3x1
      DO 336 IACT=1,6
      DO 337 IROW=1,3
      ACTVEC(IACT,IROW) =
     +     BSWIVb(IACT,IROW) - BASBAS(IACT,IROW)
  337 CONTINUE
  336 CONTINUE
C
C OCR 3045-3052: "(//////,' ACTUATOR VECTORS - BASE CORDINATES' / . 2./}"
C -> six slashes, the title, three slashes (README Deliberate changes
C 12, 14); "DO 890" ... "290 CONTINUE" -> DO 890 I=1,6; FORMAT 669
C "WI1, = X,F12.4,3X,F12.4,3X, F12 4" -> (' ACTUATOR(',I1,') = ',
C F12.4,3X,F12.4,3X,F12.4).
      WRITE(6,645)
  645 FORMAT(//////,' ACTUATOR VECTORS - BASE CORDINATES',///)
      DO 890 I=1,6
      WRITE(6,669)I,ACTVEC(I,1),ACTVEC(I,2),ACTVEC(I,3)
  669 FORMAT(' ACTUATOR(',I1,') = ',F12.4,3X,F12.4,3X,F12.4)
  890 CONTINUE
C     WRITE(5,888)
C 888 FORMAT(' HIT RETURN TO CONTINUE')
C     READ(5,*)
      RETURN
      END
C
C **********************************************************************
C OCR 3080-3081: "FORHARDTRANS(IACT EU z,VECT ¥NP VECT _OuT)" ->
C FORWARDTRANS(IACT,EUy,EUx,EUz,VECT_INP,VECT_OUT).
      SUBROUTINE FORWARDTRANS(IACT,EUy,EUx,EUz,VECT_INP,VECT_OUT)
      REAL EUy,EUx,EUz
      REAL TRANS(3,3)
      REAL VECT_INP(6,3),VECT_OUT(6,3)
C     This subroutine converts vector in platform cordinates to
C     vector in base cordinates by using EULER Angle
C     TRANSFORMATION.
C     INPUT: EUy, EUx, EUz ( ANGLES IN RADS )
C            VECT_INP (INPUT VECTOR IN PLATFORM CORDINATES)
C            IACT (INDEX ACTUATOR)
C     OUTPUT: VECT_OUT (OUTPUT VECTOR IN BASE CORDINATES)
C             Trans (TRANSFORMATION MATRIX)
      CALL Trans_MAT(EUy,EUx,EUz,Trans)
C     VECT_OUT = Trans * VECT_INP
C       3x1      3x3     3x1
      DO 334 IROW=1,3
      VECT_OUT(IACT,IROW) =
     +       TRANS(IROW,1)*VECT_INP(IACT,1)
     +     + TRANS(IROW,2)*VECT_INP(IACT,2)
     +     + TRANS(IROW,3)*VECT_INP(IACT,3)
  334 CONTINUE
      RETURN
      END
C
C **********************************************************************
C OCR 3134: "REVERSETROQS%IACT,EUy;EUx,EUz," -> REVERSE_TRANS, as the
C menu program calls it (1810).
      SUBROUTINE REVERSE_TRANS(IACT,EUy,EUx,EUz,
     +     VECT_INP,VECT_OUT)
      REAL EUy,EUx,EUz
      REAL R_TRANS(3,3)
      REAL VECT_INP(6,3),VECT_OUT(6,3)
C     This subroutine converts a vector in base cordinates
C     to a vector in platform cordinates by using EULER Angle
C     TRANSFORMATION.
C     INPUT: EUy, EUx, EUz (ANGLE IN RADS)
C            VECT_INP (INPUT VECTOR IN BASE CORDINATES)
C     OUTPUT: VECT_OUT (OUTPUT VECTOR IN PLATFORM CORDINATES)
C             R_Trans (TRANSFORMATION MATRIX)
C
C     INVERSE TRANFORMATION MATRIX (TRANSPOSE OF ORIGINAL Trans)
      CALL R_Trans_MAT(EUy,EUx,EUz,R_Trans)
C     PLATFORM_VECT = R_Trans * BASE_VECT
      DO 343 IROW=1,3
      VECT_OUT(IACT,IROW)=
     +       R_TRANS(IROW,1)*VECT_INP(IACT,1)
     +     + R_TRANS(IROW,2)*VECT_INP(IACT,2)
     +     + R_TRANS(IROW,3)*VECT_INP(IACT,3)
  343 CONTINUE
      RETURN
      END
C
C **********************************************************************
      SUBROUTINE CROSS(IACT,VECT_1,VECT_2,PRODUCT)
C     This subroutine determines the cross product of two vectors.
C     PRODUCT = VECT_1 .CROSS. VECT_2
C     INPUT: VECT_1,VECT_2 (IACT,ICOMP)
C     OUTPUT: PRODUCT
      REAL VECT_1(6,3),VECT_2(6,3),PRODUCT(6,3)
C     VECT_1 ( IACT , X Y, or Z )
C            ( 1-6  , 1,2, or 3 )
C OCR 3187-3195: the three components, garbled; each is read from its
C visible factors: X = V1(2) V2(3) - V2(2) V1(3); Y = -1.* (V1(1) V2(3)
C - V2(1) V1(3)) (3190, "-1.%"); Z = V1(1) V2(2) - V1(2) V2(1).
      PRODUCT(IACT,1) =                        ! X PRODUCT
     +       VECT_1(IACT,2)*VECT_2(IACT,3)
     +     - VECT_2(IACT,2)*VECT_1(IACT,3)
      PRODUCT(IACT,2) = -1.*                   ! Y PRODUCT
     +     ( VECT_1(IACT,1)*VECT_2(IACT,3)
     +     - VECT_2(IACT,1)*VECT_1(IACT,3) )
      PRODUCT(IACT,3) =
     +       VECT_1(IACT,1)*VECT_2(IACT,2)     ! Z PRODUCT
     +     - VECT_1(IACT,2)*VECT_2(IACT,1)
      RETURN
      END
C
C **********************************************************************
      SUBROUTINE Trans_MAT(EUy,EUx,EUz,Trans)
C     This subroutine calculates the forward TRANSFORMATION matrix
C     derived from Euler Angles,
C     INPUT: EUy,EUx,EUz (In RADS)
C     OUTPUT: TRANS(3,3)
      REAL EUy,EUx,EUz
      REAL TRANS(3,3)      ! TRANS(ROW,COLUMN)
C OCR 3222-3237: the nine entries, garbled; read as the closed form of
C Rz(EUz) Ry(EUy) Rx(EUx) (Eq 4) whose factors each line shows, in the
C order the OCR gives them (R_TRANS_MAT, 3260-3272, has the same lines
C transposed).
      TRANS(1,1) = COS(EUz)*COS(EUy)
      TRANS(1,2) = -SIN(EUz)*COS(EUx) +
     +     SIN(EUy)*COS(EUz)*SIN(EUx)
      TRANS(1,3) = SIN(EUz)*SIN(EUx) +
     +     SIN(EUy)*COS(EUz)*COS(EUx)
      TRANS(2,1) = COS(EUy)*SIN(EUz)
      TRANS(2,2) = COS(EUz)*COS(EUx)
     +     +SIN(EUz)*SIN(EUy)*SIN(EUx)
      TRANS(2,3) = -COS(EUz)*SIN(EUx)
     +     +SIN(EUz)*SIN(EUy)*COS(EUx)
      TRANS(3,1) = -SIN(EUy)
      TRANS(3,2) = COS(EUy)*SIN(EUx)
      TRANS(3,3) = COS(EUy)*COS(EUx)
      RETURN
      END
C
C **********************************************************************
      SUBROUTINE R_TRANS_MAT(EUy,EUx,EUz,R_Trans)
C     This subroutine calculates the reverse TRANSFORMATION matrix
C     derived from Euler Angles.
C     INPUT: EUy,EUx,EUz (In rads)
C     OUTPUT: R_TRANS(3,3)
      REAL EUy,EUx,EUz
      REAL R_TRANS(3,3)    ! R_TRANS(ROW,COLUMN)
C OCR 3260-3272: as Trans_MAT, transposed.
      R_TRANS(1,1)= COS(EUz)*COS(EUy)
      R_TRANS(2,1)= -SIN(EUz)*COS(EUx) +
     +     SIN(EUy)*COS(EUz)*SIN(EUx)
      R_TRANS(3,1)= SIN(EUz)*SIN(EUx) +
     +     SIN(EUy)*COS(EUz)*COS(EUx)
      R_TRANS(1,2)= COS(EUy)*SIN(EUz)
      R_TRANS(2,2)= COS(EUz)*COS(EUx)
     +     +SIN(EUz)*SIN(EUy)*SIN(EUx)
      R_TRANS(3,2)= -COS(EUz)*SIN(EUx)
     +     +SIN(EUz)*SIN(EUy)*COS(EUx)
      R_TRANS(1,3)= -SIN(EUy)
      R_TRANS(2,3)= COS(EUy)*SIN(EUx)
      R_TRANS(3,3)= COS(EUy)*COS(EUx)
      RETURN
      END
C
C **********************************************************************
      SUBROUTINE SMATRIX(EUy,EUx,EUz,Y,X,Z,
     +     BASBAS,PLAPLA,HGT,Smat,Sinmat)
C     INPUT: EUy,EUx,EUz,Y,X,Z,BASBAS,PLAPLA
C     OUTPUT: Smat,Sinmat
C     This subroutine solves for the S matrix and S Inverse matrix
C     described in the Contraves notes.
C OCR 3336-3344: the declarations, garbled; read from the uses.
      REAL Pb(3),TRANS(3,3),PLAPLA(6,3)
      REAL BASBAS(6,3),BSWIVb(6,3)
      REAL P_MINUS_XI(6,3),COMPA_S(6,3),COMPB_S(6,3)
      REAL VIT(6,3),Smat(6,6)
      REAL ACTUNI(6,3),ACTVEC(6,3),ACTLEN(6)
      REAL Sinmat(6,6),DUM_MAT(6,6)
      DIMENSION INDX(6)
      Pb(1) = X
      Pb(2) = Y
      Pb(3) = Z+HGT
C     SOLVE FOR V VECTOR
      DO 3456 IACT=1,6
      DO 3457 ICOMP=1,3
      P_MINUS_XI(IACT,ICOMP) =
     +     Pb(ICOMP) - BASBAS(IACT,ICOMP)
 3457 CONTINUE
 3456 CONTINUE
C                       T     T
C     Determine Vi = ( P-Xi) o R from contraves notes
      CALL Trans_MAT(EUy,EUx,EUz,Trans)   ! Find Trans (R matrix)
C     VIT = P_MINUS_XI o Trans
C     (1x3)  (1x3)      (3x3)
      DO 111 IACT=1,6
      VIT(IACT,1)=                         ! X COMPONENT
     +       P_MINUS_XI(IACT,1)*TRANS(1,1)
     +     + P_MINUS_XI(IACT,2)*TRANS(2,1)
     +     + P_MINUS_XI(IACT,3)*TRANS(3,1)
      VIT(IACT,2)=                         ! Y COMPONENT
     +       P_MINUS_XI(IACT,1)*TRANS(1,2)
     +     + P_MINUS_XI(IACT,2)*TRANS(2,2)
     +     + P_MINUS_XI(IACT,3)*TRANS(3,2)
      VIT(IACT,3)=                         ! Z COMPONENT
     +       P_MINUS_XI(IACT,1)*TRANS(1,3)
     +     + P_MINUS_XI(IACT,2)*TRANS(2,3)
     +     + P_MINUS_XI(IACT,3)*TRANS(3,3)
  111 CONTINUE
C     Determine the A component of Matrix S (COMPA_S)
C         = (Us x Vi)k / li     i=1,6 k=1,3
C     li  actuator length
C     Us  PLAPLA platform vectors
C     Vi  Determined above
C
C     GET ACTUATOR VECTOR AND BSWIVb
C OCR 3406-3407: "ACTUATOR(Pb,BSWIVb,EUx,EUy,EUZ, Pb. + Y,X,Z,HGT,
C ASBAS PLAPLA" -> the call of the menu program, with ACTVEC.
      CALL ACTUATOR(Pb,BSWIVb,ACTVEC,EUx,EUy,EUz,
     +     Y,X,Z,HGT,BASBAS,PLAPLA)
      DO 112 IACT=1,6
      CALL NORM(IACT,ACTVEC,ACTLEN,ACTUNI)
      CALL CROSS(IACT,PLAPLA,VIT,COMPA_S)
      DO 113 ICOMP=1,3
      COMPA_S(IACT,ICOMP) =
     +     COMPA_S(IACT,ICOMP)/ACTLEN(IACT)
  113 CONTINUE
  112 CONTINUE
C     ********** DETERMINE B PORTION OF S MATRIX **********
C OCR 3416-3423: "DO 1888 IACT— ' " ... "i888 CONTINUE" -> DO 1888
C IACT=1,6 and DO 1889 ICOMP=1,3.
      DO 1888 IACT=1,6
      DO 1889 ICOMP=1,3
      COMPB_S(IACT,ICOMP) =
     +     ( BSWIVb(IACT,ICOMP) - BASBAS(IACT,ICOMP) )/
     +     ACTLEN(IACT)
 1889 CONTINUE
 1888 CONTINUE
C     JOIN THE S MATRIX FROM A & B
C      6x6          6x3       6x3
C     S MATRIX = [ COMPA_S : COMPB_S ]
      DO 18 IACT=1,6
      DO 19 ICOMP= 1,3
      Smat(IACT,ICOMP) = COMPA_S(IACT,ICOMP)
      Smat(IACT,ICOMP+3) = COMPB_S(IACT,ICOMP)
   19 CONTINUE
   18 CONTINUE
C OCR 3439-3441: "(/N;MA (/]11171111175" ** 5 MATRIX ** 'y" -> twelve
C slashes, the title, three slashes (README Deliberate changes 12).
      WRITE(6,13)
   13 FORMAT(////////////,' ** S MATRIX ** ',///)
C OCR 3442-3446: "DO 1% IROW 1,6" -> DO 15 IROW=1,6 (15 CONTINUE).
      DO 15 IROW= 1,6
      WRITE(6,17)Smat(IROW,1),Smat(IROW,2),
     +     Smat(IROW,3),Smat(IROW,4),Smat(IROW,5),Smat(IROW,6)
   17 FORMAT(1X,F9.4,3X,F9.4,3X,F9.4,3X,F9.4,3X,F9.4,
     +     3X,F9.4,/)
   15 CONTINUE
      WRITE(6,21)
   21 FORMAT(//,' Hit Return to Continue')
      READ(5,*)
C     Find the S inverse matrix
C
C     Set dummy matrix (DUM_MAT) before calling inverse
      DO 1234 I=1,6
      DO 1235 J=1,6
      DUM_MAT(I,J)=Smat(I,J)
 1235 CONTINUE
 1234 CONTINUE
      N=6
      CALL INVERSE_MATRIX(DUM_MAT,Sinmat,INDX,N)
      WRITE(6,10)
C OCR 3479-3486: FORMAT 10 "(//, ' ****xxk S INVERSE MATRIX (Jocobian)',
C t ******'" -> (//,' ****** S INVERSE MATRIX (Jocobian)',' ******',/)
C (README Deliberate changes 12); FORMAT 40 "(1X,6(F9.4," ->
C (1X,6(F9.4,3X),/), as DMATRIX's 1726.
   10 FORMAT(//,' ****** S INVERSE MATRIX (Jocobian)',
     +     ' ******',/)
      DO 20 IROW= 1,6
      WRITE(6,40)Sinmat(IROW,1),Sinmat(IROW,2),
     +     Sinmat(IROW,3),Sinmat(IROW,4),
     +     Sinmat(IROW,5),Sinmat(IROW,6)
   40 FORMAT(1X,6(F9.4,3X),/)
   20 CONTINUE
      WRITE(6,669)
  669 FORMAT(//,' HIT RETURN TO CONTINUE')
      READ(5,*)
      RETURN
      END
C
C **********************************************************************
      SUBROUTINE INVERSE_MATRIX(A,AINV,INDX,N)
C     This subroutine is the general inverse matrix subroutine it also
C     uses subroutines LUBKSB & LUDCMP. These routines are set to solve
C     a 6X6 matrix at this time.
C     INPUT: A     Matrix to invert
C            INDX  Work space Array
C            N     Order of Matrix
C     OUTPUT: AINV Inverse Matrix of A
      REAL A(6,6),AINV(6,6)
      DIMENSION INDX(6)
C     Set initial AINV matrix to a identity matrix
      DO 100 I=1,N
      DO 100 J=1,N
      AINV(I,J)=0.0
      IF(I .EQ. J) AINV(I,J)=1.0
  100 CONTINUE
      CALL LUDCMP(A,N,N,INDX,D)
      DO 200 I=1,N
      CALL LUBKSB(A,N,N,INDX,AINV(1,I))
  200 CONTINUE
      RETURN
      END
C
C **********************************************************************
C OCR 3698-3730: LUBKSB of Numerical Recipes (1986), the lines that
C survive ("IF (II.NE.0)THEN", "DO 11 J=II,I-1", "SUM=SUM-A(I,J)*B(J)",
C "ELSE IF (SUM.NE.0.) THEN", "B(I)=SUM/A(I,I)") completed from it.
      SUBROUTINE LUBKSB(A,N,NP,INDX,B)
      REAL A(6,6),B(6)
      DIMENSION INDX(6)
      II=0
      DO 12 I=1,N
      LL=INDX(I)
      SUM=B(LL)
      B(LL)=B(I)
      IF (II.NE.0)THEN
      DO 11 J=II,I-1
      SUM=SUM-A(I,J)*B(J)
   11 CONTINUE
      ELSE IF (SUM.NE.0.) THEN
      II=I
      ENDIF
      B(I)=SUM
   12 CONTINUE
      DO 14 I=N,1,-1
      SUM=B(I)
      IF(I.LT.N)THEN
      DO 13 J=I+1,N
      SUM=SUM-A(I,J)*B(J)
   13 CONTINUE
      ENDIF
      B(I)=SUM/A(I,I)
   14 CONTINUE
      RETURN
      END
C
C **********************************************************************
C     This routine does a upper and lower decomposition on the matrix
C OCR 3736-3790: LUDCMP of Numerical Recipes (1986): Crout's method
C with implicit (scaled) partial pivoting, "DUM.GE.AAMAX" (3768), TINY
C = 1.0E-20 for a zero pivot (3739, 3781, 3787), completed from it
C where the OCR lost lines (D=1. and the row interchange's D=-D: D is
C not used by INVERSE_MATRIX).
C PAUSE 'Singular matrix.' (3746): on the VAX, PAUSE printed its text
C and waited for the operator's CONTINUE at the terminal, not for a
C line of the program's input; gfortran's PAUSE would read the next
C line of the script instead. So the text is printed and the routine
C goes on, as after CONTINUE (an all-zero row of T or S: a zero-length
C actuator).
      SUBROUTINE LUDCMP(A,N,NP,INDX,D)
      PARAMETER (NMAX=100,TINY=1.0E-20)
      DIMENSION A(6,6),INDX(6),VV(NMAX)
      D=1.
      DO 12 I=1,N
      AAMAX=0.
      DO 11 J=1,N
      IF (ABS(A(I,J)).GT.AAMAX) AAMAX=ABS(A(I,J))
   11 CONTINUE
      IF (AAMAX.EQ.0.) WRITE(6,*) 'PAUSE Singular matrix.'
      VV(I)=1./AAMAX
   12 CONTINUE
      DO 19 J=1,N
      IF (J.GT.1) THEN
      DO 14 I=1,J-1
      SUM=A(I,J)
      IF (I.GT.1)THEN
      DO 13 K=1,I-1
      SUM=SUM-A(I,K)*A(K,J)
   13 CONTINUE
      A(I,J)=SUM
      ENDIF
   14 CONTINUE
      ENDIF
      AAMAX=0.
      DO 16 I=J,N
      SUM=A(I,J)
      IF (J.GT.1)THEN
      DO 15 K=1,J-1
      SUM=SUM-A(I,K)*A(K,J)
   15 CONTINUE
      A(I,J)=SUM
      ENDIF
      DUM=VV(I)*ABS(SUM)
      IF (DUM.GE.AAMAX) THEN
      IMAX=I
      AAMAX=DUM
      ENDIF
   16 CONTINUE
      IF (J.NE.IMAX)THEN
      DO 17 K=1,N
      DUM=A(IMAX,K)
      A(IMAX,K)=A(J,K)
      A(J,K)=DUM
   17 CONTINUE
      D=-D
      VV(IMAX)=VV(J)
      ENDIF
      INDX(J)=IMAX
      IF(J.NE.N)THEN
      IF(A(J,J).EQ.0.)A(J,J)=TINY
      DUM=1./A(J,J)
      DO 18 I=J+1,N
      A(I,J)=A(I,J)*DUM
   18 CONTINUE
      ENDIF
   19 CONTINUE
      IF(A(N,N).EQ.0.)A(N,N)=TINY
      RETURN
      END
C
C **********************************************************************
      SUBROUTINE DMATRIX(Sinmat,INERTp,RMASS,Dmat)
C     This subroutine determines the D matrix from contraves notes by
C     the following;
C     Dmat = TRANSPOSE(Sinmat) * Amat * Sinmat
C     INPUT; Sinmat, INERTp,RMASS
C     OUTPUT; Dmat
C     Where
C             JX  0  0  0  0  0
C              0 JY  0  0  0  0
C     Amat =   0  0 JZ  0  0  0    JX,JY,JZ INERTIAS RESPECTIVELY
C              0  0  0  M  0  0    M MASS
C              0  0  0  0  M  0
C              0  0  0  0  0  M
C     Determine the A matrix AND TRANSPOSE(A_INV_MAT)
      REAL Amat(6,6),INERTp(3),RMASS,Dmat(6,6)
      REAL Sinmat(6,6),Sinmat_TRANS(6,6),ASinmat(6,6)
      DO 10 I=1,6
      DO 20 J=1,6
      Amat(I,J)=0.              ! INITIAL A-mat as zero
      Sinmat_TRANS(J,I)=Sinmat(I,J) ! TRANSPOSE the Sinmat
   20 CONTINUE
   10 CONTINUE
      Amat(1,1)=INERTp(1)       ! Set A-mat diagnol to it's values.
      Amat(2,2)=INERTp(2)
      Amat(3,3)=INERTp(3)
      Amat(4,4)=RMASS
      Amat(5,5)=RMASS
      Amat(6,6)=RMASS
C     ASinmat = Amat * Sinmat
C OCR 3835: "MATRIX_MULT 6X5" -> MATRIX_MULT_6X6 (3858).
      CALL MATRIX_MULT_6X6(Amat,Sinmat,ASinmat)
C     Dmat = Sinmat_Trans * ASinmat
      CALL MATRIX_MULT_6X6(Sinmat_Trans,ASinmat,Dmat)
C OCR 3841-3849: FORMAT 1723 with eleven slashes before ' ****** D-MATRIX
C ******' and three after (README Deliberate changes 12); the loop's DO
C is lost: DO 1724 IROW=1,6.
      WRITE(6,1723)
 1723 FORMAT(///////////,' ****** D-MATRIX ******',///)
      DO 1724 IROW=1,6
      WRITE(6,1726)Dmat(IROW,1),Dmat(IROW,2),Dmat(IROW,3),
     +     Dmat(IROW,4),Dmat(IROW,5),Dmat(IROW,6)
 1726 FORMAT(1X,6(F9.4,3X),/)
 1724 CONTINUE
      WRITE(6,700)
  700 FORMAT(//,' Hit Return to Continue')
      READ(5,*)
      RETURN
      END
C
C **********************************************************************
      SUBROUTINE MATRIX_MULT_6X6(A,B,PROD)
C     This subroutine multiplies two matrices (6x6) together by
C     the following:
C     PROD = A * B
C     INPUT:  MATRIX A and MATRIX B (6x6)
C     OUTPUT: PRODUCT (6x6)
      REAL A(6,6),B(6,6),PROD(6,6)
      DO 10 I=1,6
      DO 10 J=1,6
      PROD(I,J)=0.0                ! Initialize summation to 0.
      DO 10 K=1,6
      PROD(I,J) = PROD(I,J) + A(I,K)*B(K,J) ! COLUMN ROW MULTIPLICATION
   10 CONTINUE
      RETURN
      END
C
C **********************************************************************
      SUBROUTINE RATES(ICHOICE,LD,Smat,Sinmat,RATE)
C     This subroutine computes the 6 degree rates from the 6 actuator
C     rates or computes the 6 actuator rates from the 6 degree rates.
C     Input: ICHOICE, LD(6),Sinmat(6,6),Smat(6,6)
C     Output: RATE(6) or LD(6)
C     ICHOICE=1  RATE = S^-1 o LD
C     ICHOICE=2  LD   = S o RATE
C     where; LD = 6 ACTUATOR RATES
C            RATES = [3 ROTATIONAL : 3 TransLATIONAL]
      REAL LD(6),Smat(6,6),Sinmat(6,6),RATE(6)
      IF(ICHOICE .EQ. 1)THEN
      DO 10 IROW=1,6
      RATE(IROW)=0.
      DO 20 ICOL=1,6
      RATE(IROW)= RATE(IROW) + Sinmat(IROW,ICOL)*LD(ICOL)
   20 CONTINUE
   10 CONTINUE
      ENDIF
C OCR 3941-3945: the loops of ICHOICE 2 lost but for "IROH) +
C Smat(IROW,ICOL)*RATE(ICOL)" and the labels 120, 110 (3930-3931).
      IF(ICHOICE .EQ. 2)THEN
      DO 110 IROW=1,6
      LD(IROW)=0.
      DO 120 ICOL=1,6
      LD(IROW)= LD(IROW) + Smat(IROW,ICOL)*RATE(ICOL)
  120 CONTINUE
  110 CONTINUE
C OCR 3947-3957: FORMAT 140 "(////é////. ACTUATOR RATES;'," -> nine
C slashes (README Deliberate changes 12); "Do 7 s" -> DO 177 I=1,6
C (177 CONTINUE, 3937); FORMAT 141 (' L (',I1,') = ',F9.2).
      WRITE(6,140)
  140 FORMAT(/////////,' ACTUATOR RATES:',///)
      DO 177 I=1,6
      WRITE(6,141)I,LD(I)
  141 FORMAT(' L (',I1,') = ',F9.2)
  177 CONTINUE
      WRITE(6,778)
  778 FORMAT(//,' Hit Return To Continue')
      READ(5,*)
      ENDIF
      RETURN
      END
C
C **********************************************************************
C OCR 3971-3972: "TMATRIX(L,W, ;LAI PL?T +BASE_BASE ,HGT ,Mx,My, Mz + s
C Tmat | F" -> (L,W,PLAT_PLAT,BASE_BASE,HGT,Mx,My,Mz,Tmat,Fi).
      SUBROUTINE TMATRIX(L,W,PLAT_PLAT,BASE_BASE,HGT,Mx,My,Mz,
     +     Tmat,Fi)
C     This subroutine determines the T matrix & Fi array which are
C     based from Contraves notes which is used for Inverse Kinematics
C     INPUT;  L(6)  Actuator Lengths
C             W(6)  6 degree approximations
C             PLAT_PLAT (IACT,ICOMP)
C             BASE_BASE (IACT,ICOMP)
C             Mx(3,3)   Based on infinitesimal rotations
C             My(3,3)
C             Mz(3,3)
C     INTERNAL;
C             TRANS(3,3)
C             My_PSI(3,3)
C             M_U(IACT,ICOMP)     ! M * PLAT_PLAT
C             R_M_U(IACT,ICOMP)   ! R(Trans) * M * PLAT_PLAT
C     OUTPUT  Tmat(6,6),Fi(6)
C     T MATRIX CONSTUCTION BASED ON CONTRAVES NOTES
C     L1*Rbp*Mx*U1  L1*My_PSI*Rbp*U1  L1*Mz*Rbp*U1  L1*P1 L1*P2 L1*P3
C      ...            ...               ...          ...
C     L6*Rbp*Mx*U6  L6*My_PSI*Rbp*U6  L6*Mz*Rbp*U6  L6*P1 L6*P2 L6*P3
C     where:
C     Li  Actuator Vector "ACT_VECT(i,ICOMP)"
C     Rbp Forward TRANSFORMATION matrix "Trans 3x3"
C     Mx My_PSI,Mz infinitesimal rotation matrices "Mx,My_PSI,Mz"
C     Ui  Platform Swivel Vector "PLAT_PLAT(IACT,ICOMP)"
C     P1,P2,P3 Basis Vectors x,y,z "Not used directly"
C OCR 4013-4029: the declarations, garbled; read from the uses.
      REAL L(6),W(6),HGT
      REAL PLAT_PLAT(6,3),BASE_BASE(6,3)
      REAL Tmat(6,6),Fi(6),ACT_VECT(6,3),BASE_SWIV(6,3),P_VECT(3)
      REAL Mx(3,3),My(3,3),Mz(3,3),My_PSI(3,3)
      REAL TRANS(3,3)
      REAL LGUESS(6),UGUESS(6,3)
C     Dummy Arrays for multiplying
      REAL M_U(6,3),R_M_U(6,3),M_R_U(6,3)
      REAL R_U(6,3),L_R_M_U(6),L_M_R_U(6)
      ROLL = W(1)
      PITCH = W(2)
      YAW = W(3)
      FA = W(4)
      SS = W(5)
      VERT = W(6)
C     Find actuator vector for this current guess
      VERT=VERT-HGT           ! AVOID CONSIDERING HGT TWICE
C OCR 4039-4040: "ACTUATOR(Pb,BSWIVD, ACTVEC ROLL,PITCH,YAW,SS,FA,VERT,
C HGT, BASE_BASE, PLAT_PLAT}" -> with this routine's arrays P_VECT,
C BASE_SWIV, ACT_VECT (ACTVEC is not one of its variables; ACT_VECT is
C the actuator vector the rest of TMATRIX uses, 4044, 4073, 4104).
      CALL ACTUATOR(P_VECT,BASE_SWIV,ACT_VECT,ROLL,PITCH,YAW,SS,FA,
     +     VERT,HGT,BASE_BASE,PLAT_PLAT)
C     LGUESS(IACT) = NORM [ ACT_VECT(IACT) ]
      DO 338 IACT= 1,6
      CALL NORM(IACT,ACT_VECT,LGUESS,UGUESS)
  338 CONTINUE
C
C     Get TRANSFORMATION matrix for future use
      CALL Trans_MAT(PITCH,ROLL,YAW,Trans) ! GET R (Trans)
C
C     Determine infinitesimal rotation matrix
      SY=SIN(YAW)
      CY=COS(YAW)
      My_PSI(1,1) = -Mx(1,1)*SY + My(1,1)*CY
      My_PSI(1,2) = -Mx(1,2)*SY + My(1,2)*CY
      My_PSI(1,3) = -Mx(1,3)*SY + My(1,3)*CY
      My_PSI(2,1) = -Mx(2,1)*SY + My(2,1)*CY
      My_PSI(2,2) = -Mx(2,2)*SY + My(2,2)*CY
      My_PSI(2,3) = -Mx(2,3)*SY + My(2,3)*CY
      My_PSI(3,1) = -Mx(3,1)*SY + My(3,1)*CY
      My_PSI(3,2) = -Mx(3,2)*SY + My(3,2)*CY
      My_PSI(3,3) = -Mx(3,3)*SY + My(3,3)*CY
C OCR 4068-4101: the three columns, garbled; each call read from its
C visible arguments: column 1 = 2 L.(R (Mx U)), column 2 = 2 L.(My_PSI
C (R U)), column 3 = 2 L.(Mz (R U)) with R U "Predetermined above"
C (4097); "Tmat(IACT 3)=2 R_U(IACT)" (4100) -> 2.*L_M_R_U(IACT). The
C loops' labels are as the OCR gives them (10; 20 ended by "30
C CONTINUE", 30 by "20. CONTINUE"): here 10, 20, 30 in order.
C     Construct Column 1 of T matrix
      DO 10 IACT=1,6
      CALL MULT3X3_3X1(IACT,Mx,PLAT_PLAT,M_U)
      CALL MULT3X3_3X1(IACT,Trans,M_U,R_M_U)
      CALL MULT1X3_3X1(IACT,ACT_VECT,R_M_U,L_R_M_U)
      Tmat(IACT,1)=2.*L_R_M_U(IACT)
   10 CONTINUE
C     Construct Column 2 of T matrix
      DO 20 IACT=1,6
      CALL MULT3X3_3X1(IACT,Trans,PLAT_PLAT,R_U)
      CALL MULT3X3_3X1(IACT,My_PSI,R_U,M_R_U)
      CALL MULT1X3_3X1(IACT,ACT_VECT,M_R_U,L_M_R_U)
      Tmat(IACT,2)=2.*L_M_R_U(IACT)
   20 CONTINUE
C     Construct Column 3 of T matrix
      DO 30 IACT=1,6
C     R_U is Predetermined above
      CALL MULT3X3_3X1(IACT,Mz,R_U,M_R_U)
      CALL MULT1X3_3X1(IACT,ACT_VECT,M_R_U,L_M_R_U)
      Tmat(IACT,3)=2.*L_M_R_U(IACT)
   30 CONTINUE
C     Construct Column 4,5 6 of T matrix
      DO 40 IACT=1,6
      Tmat(IACT,4)=2.*(ACT_VECT(IACT,1))
      Tmat(IACT,5)=2.*(ACT_VECT(IACT,2))
      Tmat(IACT,6)=2.*(ACT_VECT(IACT,3))
   40 CONTINUE
C     Construct Fi array which is actuator length [Guess**2 - Actual**2]
C     used as cost function for the inverse kinematic estimation.
C     WRITE(5,441)
C 441 FORMAT(///////////,' *** T_MATRIX *** ',//)
C     WRITE(5,445)Tmat(I,1),Tmat(I,2),Tmat(I,3),
C    +      Tmat(I,4),Tmat(I,5),Tmat(I,6)
C 445 FORMAT(6(2X,E10.3))
C 444 CONTINUE
C     WRITE(5,446)
C 446 FORMAT(' HIT RETURN ')
C     READ(5,*)
C OCR 4119-4120: "DO 50 IACT=1" -> 1,6; "Fi(IACT) LGUESS(IACT)**Z
C L{TACT)**2" -> Fi(IACT) = LGUESS(IACT)**2 - L(IACT)**2.
      DO 50 IACT=1,6
      Fi(IACT)= LGUESS(IACT)**2 - L(IACT)**2
   50 CONTINUE
      RETURN
      END
C
C **********************************************************************
      SUBROUTINE MULT3X3_3X1(IACT,MAT3X3,MAT3X1,MATRIXP)
C     This subroutine multiplies a matrix by a vector as follows;
C     MATRIXP (3x1) = MAT3X3 (3x3) * MAT3X1 (3X1)
C     where the vector is dimensioned also by IACT (index of
C     actuator #) for convenience.
C     INPUT;  MAT3X1(IACT,ICOMP) ! VECTOR
C             IACT               ! INDEX representing actuator #
C             MAT3X3(ROW,COLUMN)
C     OUTPUT; MATRIXP(IACT,ICOMP) ! PRODUCT MATRIX
      REAL MAT3X1(6,3),MAT3X3(3,3)
      REAL MATRIXP(6,3)
C     Initialize product to zero
C OCR 4150-4152: "DO 95 I=1,3" ... "25 CONTINUE" -> 95 CONTINUE.
      DO 95 I=1,3
      MATRIXP(IACT,I)=0.
   95 CONTINUE
      DO 100 I=1,3
      MATRIXP(IACT,I) = MATRIXP(IACT,I) + MAT3X3(I,1)*MAT3X1(IACT,1) +
     +     MAT3X3(I,2)*MAT3X1(IACT,2) + MAT3X3(I,3)*MAT3X1(IACT,3)
  100 CONTINUE
      RETURN
      END
C
C **********************************************************************
      SUBROUTINE MULT1X3_3X1(IACT,MAT1X3,MAT3X1,SCALER)
C     This subroutine multiplies a (TRANSPOSE[vector] by a vector as
C     follows;
C     SCALER = MAT1X3 (1x3) * MAT3X1 (3X1)
C     where the vector is dimensioned also by IACT (index of
C     actuator #) for convenience.
C     INPUT;  MAT1X3(IACT,ICOMP) ! VECTOR
C             IACT               ! INDEX representing actuator #
C             MAT3X1(IACT)       ! VECTOR
C     OUTPUT; SCALER(IACT)       ! SCALER
      REAL MAT1X3(6,3),MAT3X1(6,3)
      REAL SCALER(6)
C     Initialize product to zero
      SCALER(IACT)=0.
      SCALER(IACT) = SCALER(IACT) + MAT1X3(IACT,1)*MAT3X1(IACT,1) +
     +     MAT1X3(IACT,2)*MAT3X1(IACT,2) + MAT1X3(IACT,3)*MAT3X1(IACT,3)
      RETURN
      END
