<?xml version='1.0' encoding='UTF-8'?>
<FDSNStationXML xmlns="http://www.fdsn.org/xml/station/1" xmlns:test="http://just.a.test/xmlns/1" schemaVersion="1.2" test:customRootAttrib="testRootAttribute">
  <Source>IRIS-DMC</Source>
  <Sender>IRIS-DMC</Sender>
  <Module>IRIS WEB SERVICE: fdsnws-station | version: 1.0.2</Module>
  <ModuleURI>https://service.iris.edu/fdsnws/station/1/query?starttime=2013-01-01&amp;network=IU&amp;sta=ANMO&amp;level=response&amp;nodata=404</ModuleURI>
  <Created>2013-04-16T06:15:28.000000Z</Created>
  <Network xmlns:test="http://just.a.test/xmlns/1" code="IU" startDate="1988-01-01T00:00:00.000000Z" endDate="2500-12-12T23:59:59.000000Z" restrictedStatus="open" test:customNetworkAttrib="testNetworkAttribute">
    <Description>Global Seismograph Network (GSN - IRIS/USGS)</Description>
    <test:CustomNetworkTag xmlns:test="http://just.a.test/xmlns/1">testNetworkTag</test:CustomNetworkTag>
    <test:CustomNestedNetworkTag xmlns:test="http://just.a.test/xmlns/1">
      <test:NestedTag1>nestedNetworkTag1</test:NestedTag1>
      <test:NestedTag2>nestedNetworkTag2</test:NestedTag2>
    </test:CustomNestedNetworkTag>
    <TotalNumberStations>252</TotalNumberStations>
    <SelectedNumberStations>1</SelectedNumberStations>
    <Station code="ANMO" startDate="2008-06-30T20:00:00.000000Z" endDate="2599-12-31T23:59:59.000000Z" restrictedStatus="open" test:customCommentAttrib="testCommentAttribute" test:customStationAttrib="testStationAttribute" test:customSiteAttrib="testSiteAttribute" test:customEquipmentAttrib="testEquipmentAttribute" test:customExtRefAttrib="testExtRefAttribute">
      <Comment id="0" test:customPersonAttrib="testPersonAttribute">
        <Value>Comment number 1</Value>
        <BeginEffectiveTime>1990-05-05T00:00:00.000000Z</BeginEffectiveTime>
        <EndEffectiveTime>2008-02-03T00:00:00.000000Z</EndEffectiveTime>
        <Author test:customPhoneAttrib="testPhoneAttribute">
          <Name>This person</Name>
          <Name>has multiple names!</Name>
          <Agency>And also</Agency>
          <Agency>many</Agency>
          <Agency>many Agencies</Agency>
          <Email>email1@mail.com</Email>
          <Email>email2@mail.com</Email>
          <Email>email3@mail.com</Email>
          <Email>email4@mail.com</Email>
          <Phone description="phone number 1">
            <CountryCode>49</CountryCode>
            <AreaCode>123</AreaCode>
            <PhoneNumber>456-7890</PhoneNumber>
          </Phone>
          <test:CustomPhoneTag>testPhoneTag</test:CustomPhoneTag>
          <test:CustomNestedPhoneTag>
            <test:NestedTag1>nestedPhoneTag1</test:NestedTag1>
            <test:NestedTag2>nestedPhoneTag2</test:NestedTag2>
          </test:CustomNestedPhoneTag>
          <Phone description="phone number 2">
            <CountryCode>34</CountryCode>
            <AreaCode>321</AreaCode>
            <PhoneNumber>129-7890</PhoneNumber>
          </Phone>
        </Author>
        <test:CustomPersonTag>testPersonTag</test:CustomPersonTag>
        <test:CustomNestedPersonTag>
          <test:NestedTag1>nestedPersonTag1</test:NestedTag1>
          <test:NestedTag2>nestedPersonTag2</test:NestedTag2>
        </test:CustomNestedPersonTag>
      </Comment>
      <test:CustomCommentTag>testCommentTag</test:CustomCommentTag>
      <test:CustomNestedCommentTag>
        <test:NestedTag1>nestedCommentTag1</test:NestedTag1>
        <test:NestedTag2>nestedCommentTag2</test:NestedTag2>
      </test:CustomNestedCommentTag>
      <test:CustomStationTag>testStationTag</test:CustomStationTag>
      <test:CustomNestedStationTag>
        <test:NestedTag1>nestedStationTag1</test:NestedTag1>
        <test:NestedTag2>nestedStationTag2</test:NestedTag2>
      </test:CustomNestedStationTag>
      <Latitude unit="DEGREES">34.94591</Latitude>
      <Longitude unit="DEGREES">-106.4572</Longitude>
      <Elevation>1820.0</Elevation>
      <Site>
        <Name>Albuquerque, New Mexico, USA</Name>
      </Site>
      <test:CustomSiteTag>testSiteTag</test:CustomSiteTag>
      <test:CustomNestedSiteTag>
        <test:NestedTag1>nestedSiteTag1</test:NestedTag1>
        <test:NestedTag2>nestedSiteTag2</test:NestedTag2>
      </test:CustomNestedSiteTag>
      <Equipment resourceId="some_id">
        <Type>Some type</Type>
        <Description>Some description</Description>
        <Manufacturer>Some manufacturer</Manufacturer>
        <Vendor>Some vendor</Vendor>
        <Model>Some model</Model>
        <SerialNumber>12345-ABC</SerialNumber>
        <InstallationDate>1990-05-05T00:00:00.000000Z</InstallationDate>
        <RemovalDate>1999-05-05T00:00:00.000000Z</RemovalDate>
        <CalibrationDate>1990-05-05T00:00:00.000000Z</CalibrationDate>
        <CalibrationDate>1992-05-05T00:00:00.000000Z</CalibrationDate>
      </Equipment>
      <test:CustomEquipmentTag>testEquipmentTag</test:CustomEquipmentTag>
      <test:CustomNestedEquipmentTag>
        <test:NestedTag1>nestedEquipmentTag1</test:NestedTag1>
        <test:NestedTag2>nestedEquipmentTag2</test:NestedTag2>
      </test:CustomNestedEquipmentTag>
      <Operator test:customOperatorAttrib="testOperatorAttribute">
        <Agency>Agency</Agency>
        <Contact>
          <Name>New Name</Name>
          <Agency>Agency</Agency>
          <Email>email@mail.com</Email>
          <Phone description="phone number 1">
            <CountryCode>49</CountryCode>
            <AreaCode>123</AreaCode>
            <PhoneNumber>456-7890</PhoneNumber>
          </Phone>
        </Contact>
        <WebSite>http://www.web.site</WebSite>
        <test:CustomOperatorTag>testOperatorTag</test:CustomOperatorTag>
        <test:CustomNestedOperatorTag>
          <test:NestedTag1>nestedOperatorTag1</test:NestedTag1>
          <test:NestedTag2>nestedOperatorTag2</test:NestedTag2>
        </test:CustomNestedOperatorTag>
      </Operator>
      <CreationDate>1989-08-29T00:00:00.000000Z</CreationDate>
      <TotalNumberChannels>117</TotalNumberChannels>
      <SelectedNumberChannels>1</SelectedNumberChannels>
      <ExternalReference>
        <URI>http://path.to/something</URI>
        <Description>Some description</Description>
      </ExternalReference>
      <test:CustomExtRefTag>testExtRefTag</test:CustomExtRefTag>
      <test:CustomNestedExtRefTag>
        <test:NestedTag1>nestedExtRefTag1</test:NestedTag1>
        <test:NestedTag2>nestedExtRefTag2</test:NestedTag2>
      </test:CustomNestedExtRefTag>
      <Channel code="BHZ" startDate="2012-03-13T08:10:00.000000Z" endDate="2599-12-31T23:59:59.000000Z" restrictedStatus="open" locationCode="10" test:customChannelAttrib="testChannelAttribute">
        <DataAvailability test:customDAAttrib="testDAAttribute">
          <Extent start="1998-10-26T20:35:58.000000Z" end="2014-07-21T12:00:00.000000Z"/>
          <test:CustomDATag>testDATag</test:CustomDATag>
          <test:CustomNestedDATag>
            <test:NestedTag1>nestedDATag1</test:NestedTag1>
            <test:NestedTag2>nestedDATag2</test:NestedTag2>
          </test:CustomNestedDATag>
        </DataAvailability>
        <test:CustomChannelTag>testChannelTag</test:CustomChannelTag>
        <test:CustomNestedChannelTag>
          <test:NestedTag1>nestedChannelTag1</test:NestedTag1>
          <test:NestedTag2>nestedChannelTag2</test:NestedTag2>
        </test:CustomNestedChannelTag>
        <Latitude unit="DEGREES">34.945913</Latitude>
        <Longitude unit="DEGREES">-106.457122</Longitude>
        <Elevation>1759.0</Elevation>
        <Depth>57.0</Depth>
        <Azimuth unit="DEGREES">0.0</Azimuth>
        <Dip unit="DEGREES">-90.0</Dip>
        <Type>CONTINUOUS</Type>
        <Type>GEOPHYSICAL</Type>
        <SampleRate unit="SAMPLES/S">40.0</SampleRate>
        <ClockDrift unit="SECONDS/SAMPLE">0.0</ClockDrift>
        <Sensor>
          <Type>Guralp CMG3-T Seismometer (borehole)</Type>
        </Sensor>
        <Response test:customStagePZAttrib="testStagePZAttribute" test:customStageCoefAttrib="testStageCoefAttribute" test:customResponseAttrib="testResponseAttribute">
          <InstrumentSensitivity test:customSensitivityAttrib="testSensitivityAttribute">
            <Value>33128300000.0</Value>
            <Frequency>0.02</Frequency>
            <test:CustomSensitivityTag>testSensitivityTag</test:CustomSensitivityTag>
            <test:CustomNestedSensitivityTag>
              <test:NestedTag1>nestedSensitivityTag1</test:NestedTag1>
              <test:NestedTag2>nestedSensitivityTag2</test:NestedTag2>
            </test:CustomNestedSensitivityTag>
            <InputUnits>
              <Name>M/S</Name>
              <Description>Velocity in Meters Per Second</Description>
            </InputUnits>
            <OutputUnits>
              <Name>COUNTS</Name>
              <Description>Digital Counts</Description>
            </OutputUnits>
            <test:CustomSensitivityTag>testSensitivityTag</test:CustomSensitivityTag>
            <test:CustomNestedSensitivityTag>
              <test:NestedTag1>nestedSensitivityTag1</test:NestedTag1>
              <test:NestedTag2>nestedSensitivityTag2</test:NestedTag2>
            </test:CustomNestedSensitivityTag>
          </InstrumentSensitivity>
          <Stage number="1">
            <PolesZeros test:customStagePZAttrib="testStagePZAttribute">
              <InputUnits>
                <Name>M/S</Name>
                <Description>Velocity in Meters Per Second</Description>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
                <Description>Volts</Description>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (RADIANS/SECOND)</PzTransferFunctionType>
              <NormalizationFactor>72698900.0</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">0.1</NormalizationFrequency>
              <Zero number="0">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="1">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Pole number="2">
                <Real>-0.0374903</Real>
                <Imaginary>0.036711</Imaginary>
              </Pole>
              <Pole number="3">
                <Real>-0.0374903</Real>
                <Imaginary>-0.036711</Imaginary>
              </Pole>
              <Pole number="4">
                <Real>-197.9</Real>
                <Imaginary>197.9</Imaginary>
              </Pole>
              <Pole number="5">
                <Real>-197.9</Real>
                <Imaginary>-197.9</Imaginary>
              </Pole>
              <Pole number="6">
                <Real>-911.1</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <test:CustomStagePZTag>testStagePZTag</test:CustomStagePZTag>
              <test:CustomNestedStagePZTag>
                <test:NestedTag1>nestedStagePZTag1</test:NestedTag1>
                <test:NestedTag2>nestedStagePZTag2</test:NestedTag2>
              </test:CustomNestedStagePZTag>
            </PolesZeros>
            <StageGain>
              <Value>19746.0</Value>
              <Frequency>0.02</Frequency>
            </StageGain>
          </Stage>
          <test:CustomStagePZTag>testStagePZTag</test:CustomStagePZTag>
          <test:CustomNestedStagePZTag>
            <test:NestedTag1>nestedStagePZTag1</test:NestedTag1>
            <test:NestedTag2>nestedStagePZTag2</test:NestedTag2>
          </test:CustomNestedStagePZTag>
          <Stage number="2">
            <Coefficients>
              <InputUnits>
                <Name>V</Name>
                <Description>Volts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">40.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1677720.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <test:CustomStageCoefTag>testStageCoefTag</test:CustomStageCoefTag>
          <test:CustomNestedStageCoefTag>
            <test:NestedTag1>nestedStageCoefTag1</test:NestedTag1>
            <test:NestedTag2>nestedStageCoefTag2</test:NestedTag2>
          </test:CustomNestedStageCoefTag>
          <Stage number="3">
            <Coefficients>
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>4.18952e-13</Numerator>
              <Numerator>0.000330318</Numerator>
              <Numerator>0.00102921</Numerator>
              <Numerator>-0.00314123</Numerator>
              <Numerator>0.000205709</Numerator>
              <Numerator>0.00152521</Numerator>
              <Numerator>-0.00623193</Numerator>
              <Numerator>0.0104801</Numerator>
              <Numerator>-0.0131202</Numerator>
              <Numerator>0.0107821</Numerator>
              <Numerator>-0.00144455</Numerator>
              <Numerator>-0.0158729</Numerator>
              <Numerator>0.0395074</Numerator>
              <Numerator>-0.0651036</Numerator>
              <Numerator>0.0853716</Numerator>
              <Numerator>-0.0891913</Numerator>
              <Numerator>0.0500619</Numerator>
              <Numerator>0.837233</Numerator>
              <Numerator>0.266723</Numerator>
              <Numerator>-0.166693</Numerator>
              <Numerator>0.095284</Numerator>
              <Numerator>-0.0509218</Numerator>
              <Numerator>0.0161458</Numerator>
              <Numerator>0.00706362</Numerator>
              <Numerator>-0.0183877</Numerator>
              <Numerator>0.0199414</Numerator>
              <Numerator>-0.0154895</Numerator>
              <Numerator>0.00852735</Numerator>
              <Numerator>-0.00255789</Numerator>
              <Numerator>-0.00181103</Numerator>
              <Numerator>0.00242649</Numerator>
              <Numerator>-0.00375769</Numerator>
              <Numerator>0.000467293</Numerator>
              <Numerator>0.000633072</Numerator>
              <Numerator>-1.56874e-06</Numerator>
              <Numerator>-1.2548e-05</Numerator>
              <Numerator>3.21041e-07</Numerator>
              <Numerator>-2.63324e-08</Numerator>
              <Numerator>-5.09997e-08</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">40.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.43046</Delay>
              <Correction>0.43046</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <test:CustomResponseTag>testResponseTag</test:CustomResponseTag>
          <test:CustomNestedResponseTag>
            <test:NestedTag1>nestedResponseTag1</test:NestedTag1>
            <test:NestedTag2>nestedResponseTag2</test:NestedTag2>
          </test:CustomNestedResponseTag>
        </Response>
      </Channel>
    </Station>
  </Network>
  <test:CustomRootTag xmlns:test="http://just.a.test/xmlns/1">testRootTag</test:CustomRootTag>
  <test:CustomNestedRootTag xmlns:test="http://just.a.test/xmlns/1">
    <test:NestedTag1 nestedTagAttrib="testNestedAttribute">nestedRootTag1</test:NestedTag1>
    <test:NestedTag2>nestedRootTag2</test:NestedTag2>
  </test:CustomNestedRootTag>
</FDSNStationXML>
