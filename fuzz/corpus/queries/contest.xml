<?xml version="1.0"?>
<property-set xmlns="http://mcc.lip6.fr/">
  <property>
    <id>robust-ReachabilityCardinality-00</id>
    <description>Automatically generated</description>
    <formula>
      <exists-path>
        <finally>
          <integer-le>
            <integer-constant>1</integer-constant>
            <tokens-count><place>P7</place><place>P11</place></tokens-count>
          </integer-le>
        </finally>
      </exists-path>
    </formula>
  </property>
  <property>
    <id>robust-CTLFireability-01</id>
    <description>Automatically generated</description>
    <formula>
      <all-paths>
        <globally>
          <exists-path><finally><is-fireable><transition>T9</transition></is-fireable></finally></exists-path>
        </globally>
      </all-paths>
    </formula>
  </property>
  <property>
    <id>robust-LTLCardinality-02</id>
    <description>Automatically generated</description>
    <formula>
      <all-paths>
        <globally>
          <finally><integer-le><tokens-count><place>P8</place></tokens-count><integer-constant>0</integer-constant></integer-le></finally>
        </globally>
      </all-paths>
    </formula>
  </property>
  <property>
    <id>robust-UpperBounds-03</id>
    <description>Automatically generated</description>
    <formula><place-bound><place>P2</place><place>P6</place></place-bound></formula>
  </property>
</property-set>
