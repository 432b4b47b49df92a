C ======================================================================
C A helper of the listing oracle's tests (not part of the listing):
C CONFIG's joints and HGT, then DCOSD and DSIND of the angles read from
C standard input, each to 17 significant digits (every double written
C so reads back exactly). CONFIG's screens and pauses come first: four
C empty lines answer its pauses.
C ======================================================================
      PROGRAM CONFIG_BITS
      REAL BASBAS(6,3),PLAPLA(6,3)
      REAL*8 X
      CALL CONFIG(BASBAS,PLAPLA,HGT)
      WRITE(6,'(A)') ' JOINTS'
      DO 10 I=1,6
      WRITE(6,20) (BASBAS(I,K),K=1,3)
   10 CONTINUE
      DO 11 I=1,6
      WRITE(6,20) (PLAPLA(I,K),K=1,3)
   11 CONTINUE
      WRITE(6,20) HGT
   20 FORMAT(3ES26.17)
      WRITE(6,'(A)') ' DEGREES'
   30 READ(5,*,END=40) X
      WRITE(6,20) X,DCOSD(X),DSIND(X)
      GOTO 30
   40 STOP
      END
